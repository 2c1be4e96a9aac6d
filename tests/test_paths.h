#pragma once
// Where the tests find ../shared (the project's sibling folder) and write scratch files.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "build_info.h"
#include "src/util/error.h"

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

// Writes `text` to dir/name and returns the path.
inline std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// The message of the bench::Error that f throws, or "" when it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace bench
