// The config's YAML layer: parse, the document check (duplicate keys, alias bombs), conversion
// to JSON with ${VAR} expansion, typed reads. YAML syntax errors and bench::Error are fine.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "src/io/yaml_reader.h"
#include "src/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception&) {
    return 0;
  }
  try {
    checkYamlDocument(root, "fuzz.yaml", 20000);
    const YamlReader r(root, "fuzz.yaml", "");
    (void)r.toJson();
    if (r.isMap()) {
      (void)r.text("name", "");
      (void)r.integer("repeats", 1, 1, 10000);
      (void)r.number("timeout", 1);
      if (r.has("frames")) (void)r.integers("frames", -1, 1000000000);
      if (r.has("only")) (void)r.texts("only");
    }
  } catch (const Error&) {
  }
  return 0;
}
