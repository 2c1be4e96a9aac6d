#pragma once
// Running external tools (COLMAP, CloudCompare, ...) from inside a pipeline process.
#include <string>
#include <vector>

namespace bench {

// True when `program` is found on PATH (or is an executable path).
bool programAvailable(const std::string& program);

// Runs argv with stdout and stderr appended to log_path; returns the exit code (128 + signal
// when killed). Throws bench::Error when the program cannot be started.
int runCommand(const std::vector<std::string>& argv, const std::string& log_path);

// Runs argv and returns what it printed (stdout and stderr), at most max_bytes.
std::string captureCommand(const std::vector<std::string>& argv, std::size_t max_bytes = 1 << 16);

// Last `lines` lines of a text file (for error messages).
std::string tailOfFile(const std::string& path, int lines);

}  // namespace bench
