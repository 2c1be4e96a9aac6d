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

fs::path childScratch(const std::string& name, pid_t child) {
  return fs::temp_directory_path() / ("bench-test-" + name + "-" + std::to_string(child));
}

TEST(Scratch, AFolderIsRemovedWhenItsProcessEnds) {
  ::unsetenv("BENCH_KEEP_SCRATCH");
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  inChild([&] {
    const std::string d = scratchDir("scratch-removed");
    writeText(d, "a.txt", "a");
    const pid_t me = ::getpid();
    (void)!::write(fds[1], &me, sizeof me);
  });
  pid_t child = 0;
  ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(fds[0]);
  ::close(fds[1]);
  EXPECT_FALSE(fs::exists(childScratch("scratch-removed", child)));
}

TEST(Scratch, AFolderStaysAfterAFailedTestAndWhenAskedTo) {
  for (const bool fail : {true, false}) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    inChild([&] {
      if (fail) {
        ::unsetenv("BENCH_KEEP_SCRATCH");
      } else {
        ::setenv("BENCH_KEEP_SCRATCH", "1", 1);
      }
      scratchDir("scratch-kept");
      const pid_t me = ::getpid();
      (void)!::write(fds[1], &me, sizeof me);
      if (fail) ADD_FAILURE() << "the child's planned failure (it keeps its scratch folder)";
    });
    pid_t child = 0;
    ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
    ::close(fds[0]);
    ::close(fds[1]);
    const fs::path kept = childScratch("scratch-kept", child);
    EXPECT_TRUE(fs::is_directory(kept)) << (fail ? "after a failure" : "with BENCH_KEEP_SCRATCH");
    fs::remove_all(kept);
  }
}

TEST(Scratch, KeepZeroRemovesItEvenAfterAFailedTest) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  inChild([&] {
    ::setenv("BENCH_KEEP_SCRATCH", "0", 1);
    scratchDir("scratch-zero");
    const pid_t me = ::getpid();
    (void)!::write(fds[1], &me, sizeof me);
    ADD_FAILURE() << "the child's planned failure (BENCH_KEEP_SCRATCH=0 removes its folder all the same)";
  });
  pid_t child = 0;
  ASSERT_EQ(::read(fds[0], &child, sizeof child), static_cast<ssize_t>(sizeof child));
  ::close(fds[0]);
  ::close(fds[1]);
  EXPECT_FALSE(fs::exists(childScratch("scratch-zero", child)));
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
