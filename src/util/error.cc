#include "src/util/error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace bench {

std::string SourceLine::text() const {
  if (file.empty()) return "";
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

namespace {
std::string inputErrorText(const SourceLine& at, const std::string& key, const std::string& message) {
  std::string s;
  for (const std::string& part : {at.text(), key})
    if (!part.empty()) s += part + ": ";
  return s + message;
}
}  // namespace

InputError::InputError(SourceLine at, std::string key, std::string message)
    : Error(inputErrorText(at, key, message)), at_(std::move(at)), key_(std::move(key)), message_(std::move(message)) {}

InputError fileError(const std::string& file, long line, const std::string& message) { return InputError({file, line}, "", message); }

bool isDiskErrno(int e) { return e == ENOSPC || e == EDQUOT || e == EROFS; }

std::string unreadableReason(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT) return "no such file";
    if (errno == EACCES) return "permission denied (a folder on the way may not be entered)";
    if (errno == ENOTDIR) return "a part of the path is a file, not a folder";
    return std::string("cannot look at it (") + std::strerror(errno) + ")";
  }
  if (S_ISDIR(st.st_mode)) return "it is a folder, not a file";
  if (::access(path.c_str(), R_OK) != 0) return errno == EACCES ? "permission denied (this user may not read it)" : std::strerror(errno);
  return "";
}

void requireReadableFile(const std::string& path, const std::string& what) {
  const std::string why = unreadableReason(path);
  if (!why.empty()) throw fileError(path, 0, "cannot open " + what + ": " + why);
}

}  // namespace bench
