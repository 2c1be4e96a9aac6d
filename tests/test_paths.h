#pragma once
// Where the tests find ../shared (the project's sibling folder) and write scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "build_info.h"

namespace bench {

inline std::string sharedDir() {
  if (const char* s = std::getenv("BENCH_SHARED_DIR")) return s;
  return (std::filesystem::path(BENCH_SOURCE_DIR) / ".." / "shared").lexically_normal().string();
}

// A fresh scratch folder, private to this test process (ctest runs test processes in parallel).
inline std::string scratchDir(const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("bench-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p.string();
}

}  // namespace bench
