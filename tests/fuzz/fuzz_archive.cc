// The archive reader (src/data/archive.cc through libarchive: zip, tar, gzip, bzip2, xz, ...)
// on any bytes: bench::Error is fine; a crash, a sanitizer report, any other exception, or a
// file written outside the destination folder (a member's name that escaped the checks) is a
// finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "src/data/archive.h"
#include "src/util/error.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  namespace fs = std::filesystem;
  const std::string archive = bench::fuzzFile(data, size, "a.bin");
  const fs::path root = fs::path(archive).parent_path() / "out";
  const fs::path dest = root / "dest";
  std::error_code ec;
  fs::remove_all(root, ec);
  fs::create_directories(dest, ec);
  try {
    std::vector<std::string> skipped;
    (void)bench::extractArchive(archive, dest.string(), {}, &skipped);
  } catch (const bench::Error&) {
  }
  // Nothing beside the destination: no member wrote outside it.
  for (const auto& e : fs::directory_iterator(root, ec))
    if (e.path() != dest) __builtin_trap();
  for (auto it = fs::recursive_directory_iterator(dest, ec); !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
    if (fs::is_symlink(it->symlink_status(ec))) __builtin_trap();  // links are never written
  fs::remove_all(root, ec);
  return 0;
}
