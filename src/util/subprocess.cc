#include "src/util/subprocess.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include "src/util/error.h"

namespace bench {
namespace {

std::vector<char*> cargs(const std::vector<std::string>& argv) {
  std::vector<char*> a;
  for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  return a;
}

int decode(int status) {
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return -1;
}

}  // namespace

bool programAvailable(const std::string& program) {
  if (program.find('/') != std::string::npos) return ::access(program.c_str(), X_OK) == 0;
  const char* path = std::getenv("PATH");
  if (!path) return false;
  std::stringstream ss(path);
  std::string dir;
  while (std::getline(ss, dir, ':'))
    if (!dir.empty() && ::access((dir + "/" + program).c_str(), X_OK) == 0) return true;
  return false;
}

int runCommand(const std::vector<std::string>& argv, const std::string& log_path) {
  if (argv.empty()) throw Error("runCommand: empty command");
  if (!programAvailable(argv[0])) throw Error("'" + argv[0] + "' is not installed or not on PATH");
  {
    std::ofstream log(log_path, std::ios::app);
    log << "$";
    for (const std::string& a : argv) log << " " << a;
    log << "\n";
  }
  auto a = cargs(argv);  // before fork: the child of a multi-threaded process must not allocate
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot fork to run " + argv[0]);
  if (pid == 0) {
    const int fd = ::open(log_path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
    if (fd >= 0) {
      ::dup2(fd, 1);
      ::dup2(fd, 2);
      ::close(fd);
    }
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::execvp(a[0], a.data());
    _exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw Error("waitpid failed for " + argv[0]);
  }
  return decode(status);
}

std::string captureCommand(const std::vector<std::string>& argv, std::size_t max_bytes) {
  if (argv.empty() || !programAvailable(argv[0])) return "";
  int fds[2];
  if (::pipe(fds) != 0) return "";
  auto a = cargs(argv);
  const pid_t pid = ::fork();
  if (pid < 0) return "";
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    ::close(fds[0]);
    ::close(fds[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::execvp(a[0], a.data());
    _exit(127);
  }
  ::close(fds[1]);
  std::string out;
  char buf[4096];
  ssize_t n;
  while ((n = ::read(fds[0], buf, sizeof buf)) > 0)
    if (out.size() < max_bytes) out.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status;
  ::waitpid(pid, &status, 0);
  return out;
}

std::string tailOfFile(const std::string& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> q;
  std::string line;
  while (std::getline(in, line)) {
    q.push_back(line);
    if (static_cast<int>(q.size()) > lines) q.pop_front();
  }
  std::string out;
  for (const std::string& l : q) out += l + "\n";
  return out;
}

}  // namespace bench
