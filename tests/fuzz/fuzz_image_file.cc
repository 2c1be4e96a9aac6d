// Image files as the dataset loaders read them without OpenCV (src/io/image_file.h): the size
// from a PNG, JPEG, PNM or BMP header, and a 16-bit grey PNG decoded (ICL-NUIM's depth).
// bench::Error is fine, anything else is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "src/io/image_file.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace bench;
  const std::string path = fuzzFile(data, size, "image");
  try {
    int w = 0, h = 0;
    imageFileSize(path, w, h);
  } catch (const Error&) {
  }
  try {
    const GreyImage16 img = readGreyPng16(path);
    if (img.pixels.size() != static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height)) __builtin_trap();
  } catch (const Error&) {
  }
  return 0;
}
