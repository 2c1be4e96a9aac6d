#pragma once
// One isolated run: a child process in its own process group, its output captured line by line
// into a log, a wall-clock timeout, and its resource usage (CPU, peak RSS) when it ends.
#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace bench {

struct ProcessResult {
  int exit_code = -1;  // when it exited
  int signal = 0;      // when a signal ended it
  bool timed_out = false;
  bool interrupted = false;  // stopped because the user interrupted the harness
  double wall_s = 0, cpu_s = 0;
  double peak_rss_mb = 0;
  bool ok() const { return exit_code == 0 && signal == 0 && !timed_out && !interrupted; }
  std::string describe() const;  // "exited with code 2", "killed by signal 11 (Segmentation fault)", ...
};

// Runs argv (argv[0] a path). Every output line goes to `log_path` and to on_line. The whole
// process group is killed on timeout or when *interrupt becomes true.
ProcessResult runIsolated(const std::vector<std::string>& argv, const std::string& log_path, double timeout_s,
                          const std::function<void(const std::string&)>& on_line, const std::atomic<bool>* interrupt);

}  // namespace bench
