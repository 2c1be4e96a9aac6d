// The run's process keeps the memory it frees (src/util/allocator.h): a frame-sized block comes
// from the heap rather than a mapping of its own, and once freed it stays with the process for
// the next one. (This machine's kernel does not count page faults, so the test reads the
// allocator's own figures.) Each case runs in a child process of its own, as the allocator's
// settings and state are the whole process's.
#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include "src/util/allocator.h"

namespace {

// In a child: a 24 MB block allocated, written and freed. Exit code: 1 when it was a mapping of
// its own while held, +2 when its memory left the process once freed (0: heap, kept).
int whereABlockGoes(bool keep) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (keep && !bench::keepFreedMemory()) _exit(8);
    constexpr std::size_t kBytes = 24u << 20;
    char* p = static_cast<char*>(std::malloc(kBytes));
    std::memset(p, 1, kBytes);
    asm volatile("" : : "r"(p) : "memory");  // the block is used: the compiler keeps it
    const bool mapped = mallinfo2().hblkhd >= kBytes;
    std::free(p);
    const bool released = mallinfo2().fordblks < kBytes;
    _exit((mapped ? 1 : 0) + (released ? 2 : 0));
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(Allocator, AFrameSizedBlockComesFromTheHeapAndStaysOnceFreed) {
  EXPECT_EQ(whereABlockGoes(true), 0);
  // glibc's own settings: a mapping of its own, unmapped when freed (each frame's buffers new
  // pages to fault in). Shows the measure above can tell the two apart.
  EXPECT_EQ(whereABlockGoes(false), 3);
}

}  // namespace
