#pragma once
// A run's whole process tree ends with the run. `bench _cell` calls superviseTree: it becomes a
// child subreaper (every process the run starts, even one that daemonises with `setsid ... &`,
// stays its descendant), runs `work` in a forked child, and when that child ends — or when the
// supervisor is told to stop (SIGTERM on timeout or interrupt; the parent-death signal when
// bench itself is killed) — it ends every descendant still alive, reaps them, and exits with the
// work's status (re-raising the signal that ended it).
#include <functional>
#include <vector>

#include <sys/types.h>

namespace bench {

[[noreturn]] void superviseTree(const std::function<int()>& work);

// The live descendants of `root` (from /proc), children before grandchildren.
std::vector<pid_t> descendantsOf(pid_t root);

}  // namespace bench
