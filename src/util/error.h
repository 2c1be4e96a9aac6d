#pragma once
// Errors that name where the bad input is: a file, a line, a config key.
#include <stdexcept>
#include <string>

namespace bench {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// A write that failed because of the disk itself (full, over quota, read-only): every write after
// it would fail alike, so a matrix stops starting runs (src/runner/run_cell.cc).
class DiskError : public Error {
 public:
  using Error::Error;
};
// Whether errno `e` is such a failure (ENOSPC, EDQUOT, EROFS).
bool isDiskErrno(int e);

// "file:line: message" (line omitted when <= 0).
Error fileError(const std::string& file, long line, const std::string& message);

// Why `path` cannot be read as a file, in words ("" when it can): it does not exist, it is a
// folder, this user may not read it. One place, so that no reader calls a folder "empty" or
// permission denied "missing".
std::string unreadableReason(const std::string& path);
// Throws fileError(path, "cannot open WHAT: REASON") when unreadableReason says so.
void requireReadableFile(const std::string& path, const std::string& what);

}  // namespace bench
