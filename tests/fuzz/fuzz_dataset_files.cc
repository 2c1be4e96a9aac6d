// The dataset layouts' small text files: intrinsics (4 or 9 numbers), 4x4 poses (7-Scenes,
// Castle) through the pose check, Strecha camera files (26 numbers), ViSP XML settings.
// bench::Error is fine, anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "datasets/loaders/number_files.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string path = fuzzFile(data, size, "numbers.txt");
  for (std::size_t count : {4u, 9u, 16u, 26u}) {
    try {
      const std::vector<double> v = readNumbers(path, count);
      if (count == 16) (void)poseFromRows(v, path);
    } catch (const Error&) {
    }
  }
  const std::string xml(reinterpret_cast<const char*>(data), size);
  for (const char* tag : {"px", "py", "u0", "v0"}) (void)xmlNumber(xml, tag, 1.0);
  return 0;
}
