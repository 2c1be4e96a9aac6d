#pragma once
// One `bench run` (or collect, or summary) per results folder at a time: an flock on
// RUN_DIR/.lock, which holds the owner's pid. The lock ends with the process (even a killed
// one), and is not inherited by the runs it starts.
#include <string>

namespace bench {

class FolderLock {
 public:
  // Takes the lock or throws naming the holder's pid; with `wait`, waits for it instead.
  FolderLock(const std::string& run_dir, const std::string& what, bool wait);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace bench
