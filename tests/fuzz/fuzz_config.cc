// The whole config: every section (datasets, pipelines, evaluation, executor), every check, with
// the pipelines' params read (every value converted as a pipeline would) instead of building the
// pipelines. bench::Error is fine; anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/config/config.h"
#include "src/util/error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const RunConfig c = parseConfigWith(text, "fuzz.yaml", [](const std::string&, Params p) {
      for (auto it = p.values().begin(); it != p.values().end(); ++it) {
        const nlohmann::json& v = it.value();
        if (v.is_number_integer())
          (void)p.integer(it.key(), 0);
        else if (v.is_number())
          (void)p.number(it.key(), 0);
        else if (v.is_boolean())
          (void)p.boolean(it.key(), false);
        else if (v.is_string())
          (void)p.text(it.key(), "");
      }
    });
    for (const auto& d : c.datasets) (void)DatasetSpec::fromJson(d.toJson());
    for (const auto& p : c.pipelines) (void)PipelineSpec::fromJson(p.toJson());
    (void)evalOptionsFromJson(evalOptionsToJson(c.eval));
  } catch (const Error&) {
  }
  return 0;
}
