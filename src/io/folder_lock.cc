#include "src/io/folder_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

FolderLock::FolderLock(const std::string& run_dir, const std::string& what, bool wait) {
  std::filesystem::create_directories(run_dir);
  const std::string path = (std::filesystem::path(run_dir) / ".lock").string();
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw Error(path + ": cannot open the results folder's lock (" + std::strerror(errno) + ")");
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    if (errno != EWOULDBLOCK) {
      const std::string e = std::strerror(errno);
      ::close(fd_);
      throw Error(path + ": cannot lock the results folder (" + e + ")");
    }
    char buf[128] = {0};
    (void)!::pread(fd_, buf, sizeof buf - 1, 0);
    const std::string holder = trim(buf);
    if (!wait) {
      ::close(fd_);
      throw Error(run_dir + " is in use by another bench (" + (holder.empty() ? std::string("pid unknown") : holder) +
                  "); wait for it to end, or pass --wait");
    }
    std::fprintf(stderr, "%s is in use by another bench (%s); waiting\n", run_dir.c_str(), holder.c_str());
    while (::flock(fd_, LOCK_EX) != 0)
      if (errno != EINTR) throw Error(path + ": cannot lock the results folder (" + std::strerror(errno) + ")");
  }
  const std::string me = "pid " + std::to_string(::getpid()) + ", " + what + "\n";
  if (::ftruncate(fd_, 0) == 0) (void)!::pwrite(fd_, me.data(), me.size(), 0);
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);
}

}  // namespace bench
