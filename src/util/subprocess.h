#pragma once
// Running external tools (COLMAP, CloudCompare, ...) from inside a pipeline process.
#include <string>
#include <vector>

namespace bench {

// The executable `name` in the running executable's folder (bench-full beside bench, bench-open3d
// beside either); "" when /proc/self/exe cannot be read.
std::string besideSelf(const std::string& name);

// True when `program` is found on PATH (or is an executable path).
bool programAvailable(const std::string& program);

// Runs argv with stdout and stderr appended to log_path; returns the exit code (128 + signal
// when killed). Throws bench::Error when the program cannot be started.
int runCommand(const std::vector<std::string>& argv, const std::string& log_path);

// Runs argv and returns what it printed (stdout and stderr), at most max_bytes.
std::string captureCommand(const std::vector<std::string>& argv, std::size_t max_bytes = 1 << 16);

// Runs argv with stdin from /dev/null; stdout and stderr kept apart (each at most max_bytes).
// exit_code is 127 when the program cannot be found, 128 + signal when a signal ended it.
struct CommandOutput {
  int exit_code = -1;
  std::string out, err;
};
CommandOutput execCapture(const std::vector<std::string>& argv, std::size_t max_bytes = 1 << 20);

// Last `lines` lines of a text file (for error messages).
std::string tailOfFile(const std::string& path, int lines);

}  // namespace bench
