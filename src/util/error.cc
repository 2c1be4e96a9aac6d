#include "src/util/error.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace bench {

Error fileError(const std::string& file, long line, const std::string& message) {
  if (line > 0) return Error(file + ":" + std::to_string(line) + ": " + message);
  return Error(file + ": " + message);
}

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
