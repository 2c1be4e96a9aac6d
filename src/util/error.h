#pragma once
// Errors that name where the bad input is: a file, a line, a config key.
#include <stdexcept>
#include <string>

namespace bench {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// A place in the user's input: a file and a line in it (0: the whole file, or not known).
struct SourceLine {
  std::string file;
  long line = 0;
  std::string text() const;  // "file:line", "file", or "" when nothing is known
};

// Input that parses but cannot be used, with where it is: the file and line, the key path
// ("pipelines[1].params.max_keypoints", "--delta"; "" when a line is the place) and what is
// wrong. what() is "file:line: key: message", of the parts known. The one error for a place in
// the user's input (config keys, data files' lines, bench eval's flags): a caller reads the
// parts, never the text.
class InputError : public Error {
 public:
  InputError(SourceLine at, std::string key, std::string message);
  const SourceLine& at() const { return at_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLine at_;
  std::string key_, message_;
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
InputError fileError(const std::string& file, long line, const std::string& message);

// Why `path` cannot be read as a file, in words ("" when it can): it does not exist, it is a
// folder, this user may not read it. One place, so that no reader calls a folder "empty" or
// permission denied "missing".
std::string unreadableReason(const std::string& path);
// Throws fileError(path, "cannot open WHAT: REASON") when unreadableReason says so.
void requireReadableFile(const std::string& path, const std::string& what);

}  // namespace bench
