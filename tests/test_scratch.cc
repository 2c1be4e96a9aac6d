// The tests' scratch folders go when the test process ends, stay after a failure, and a forked
// child (the fault tests fork) never removes its parent's.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>

#include "tests/test_paths.h"

namespace bench {
namespace {

namespace fs = std::filesystem;

// Runs f in a child process that then ends with exit(0), so the child's static objects are
// destroyed as a test process's are; returns the child's exit status.
int inChild(const std::function<void()>& f) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    f();
    std::exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return status;
}

// The scratch folder `name` that a child made: the child sets BENCH_KEEP_SCRATCH to `keep` (null:
// unset), makes the folder and, with `fail`, fails a test of its own before it ends.
fs::path folderOfAChild(const std::string& name, const char* keep, bool fail) {
  int fds[2];
  if (::pipe(fds) != 0) return {};
  inChild([&] {
    if (keep)
      ::setenv("BENCH_KEEP_SCRATCH", keep, 1);
    else
      ::unsetenv("BENCH_KEEP_SCRATCH");
    scratchDir(name);
    const pid_t me = ::getpid();
    (void)!::write(fds[1], &me, sizeof me);
    if (fail) ADD_FAILURE() << "the child's planned failure (it decides whether its scratch folder stays)";
  });
  pid_t child = 0;
  const bool read = ::read(fds[0], &child, sizeof child) == static_cast<ssize_t>(sizeof child);
  ::close(fds[0]);
  ::close(fds[1]);
  return read ? fs::temp_directory_path() / ("bench-test-" + name + "-" + std::to_string(child)) : fs::path();
}

TEST(Scratch, AFolderIsRemovedWhenItsProcessEnds) {
  const fs::path p = folderOfAChild("scratch-removed", nullptr, false);
  ASSERT_FALSE(p.empty());
  EXPECT_FALSE(fs::exists(p));
}

TEST(Scratch, AFolderStaysAfterAFailedTestAndWhenAskedTo) {
  for (const bool fail : {true, false}) {
    const fs::path p = folderOfAChild("scratch-kept", fail ? nullptr : "1", fail);
    ASSERT_FALSE(p.empty());
    EXPECT_TRUE(fs::is_directory(p)) << (fail ? "after a failure" : "with BENCH_KEEP_SCRATCH=1");
    fs::remove_all(p);
  }
}

TEST(Scratch, KeepZeroRemovesItEvenAfterAFailedTest) {
  const fs::path p = folderOfAChild("scratch-zero", "0", true);
  ASSERT_FALSE(p.empty());
  EXPECT_FALSE(fs::exists(p));
}

TEST(Scratch, AForkedChildLeavesItsParentsFolders) {
  ::unsetenv("BENCH_KEEP_SCRATCH");
  const std::string d = scratchDir("scratch-parent");
  writeText(d, "a.txt", "a");
  EXPECT_EQ(inChild([] {}), 0);
  EXPECT_TRUE(fs::exists(d + "/a.txt"));
}

}  // namespace
}  // namespace bench
