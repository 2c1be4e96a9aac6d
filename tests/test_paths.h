#pragma once
// Where the tests find ../shared (the project's sibling folder) and write scratch files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "build_info.h"
#include "src/util/error.h"

namespace bench {

inline std::string sharedDir() {
  if (const char* s = std::getenv("BENCH_SHARED_DIR")) return s;
  return (std::filesystem::path(BENCH_SOURCE_DIR) / ".." / "shared").lexically_normal().string();
}

// The scratch folders this test process made. They are removed when it ends (a full test run
// writes gigabytes), except after a failed test, when they are kept for a look and named on
// stderr. BENCH_KEEP_SCRATCH=1 keeps them always, BENCH_KEEP_SCRATCH=0 never (the mutation check,
// whose tests fail on purpose). A forked child that exits removes only the folders
// it made itself, never its parent's.
class ScratchFolders {
 public:
  void add(const std::filesystem::path& p) { folders_.push_back({::getpid(), p}); }
  ScratchFolders() = default;
  ScratchFolders(const ScratchFolders&) = delete;
  ScratchFolders& operator=(const ScratchFolders&) = delete;
  ~ScratchFolders() {
    const char* asked = std::getenv("BENCH_KEEP_SCRATCH");
    const bool keep = asked ? std::string(asked) != "0" : ::testing::UnitTest::GetInstance()->Failed();
    for (const auto& [maker, p] : folders_) {
      if (maker != ::getpid()) continue;
      std::error_code ec;
      if (keep) {
        std::fprintf(stderr, "scratch folder kept: %s\n", p.c_str());
      } else if (std::filesystem::remove_all(p, ec) == static_cast<std::uintmax_t>(-1) || ec) {
        std::fprintf(stderr, "scratch folder not removed: %s (%s)\n", p.c_str(), ec.message().c_str());
      }
    }
  }

 private:
  std::vector<std::pair<pid_t, std::filesystem::path>> folders_;
};

// A fresh scratch folder, private to this test process (ctest runs test processes in parallel),
// removed when the process ends (see ScratchFolders).
inline std::string scratchDir(const std::string& name) {
  static ScratchFolders made;
  const std::filesystem::path p = std::filesystem::temp_directory_path() / ("bench-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  made.add(p);
  return p.string();
}

// Writes `text` to dir/name and returns the path.
inline std::string writeText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string p = dir + "/" + name;
  std::ofstream(p) << text;
  return p;
}

// A config written to dir/name; returns its path.
inline std::string writeConfig(const std::string& dir, const std::string& text, const std::string& name = "config.yaml") {
  return writeText(dir, name, text);
}

// The message of the E (a bench::Error by default) that f throws, or "" when it throws none.
template <class E = Error>
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

// Whether f throws an E (a bench::Error by default) whose message holds `part`; on failure the
// message it threw, or that it threw none.
template <class E = Error>
::testing::AssertionResult throwsWith(const std::function<void()>& f, const std::string& part) {
  try {
    f();
  } catch (const E& e) {
    if (std::string(e.what()).find(part) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the error '" << e.what() << "' does not say '" << part << "'";
  }
  return ::testing::AssertionFailure() << "no error (one saying '" << part << "' was expected)";
}

}  // namespace bench
