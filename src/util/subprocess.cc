#include "src/util/subprocess.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <sstream>

#include "src/util/error.h"

namespace bench {

std::string besideSelf(const std::string& name) {
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return "";
  self[n] = '\0';
  const std::string path(self);
  return path.substr(0, path.rfind('/') + 1) + name;
}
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
  const CommandOutput o = execCapture(argv, max_bytes);
  return (o.out + o.err).substr(0, max_bytes);
}

CommandOutput execCapture(const std::vector<std::string>& argv, std::size_t max_bytes) {
  CommandOutput r;
  if (argv.empty() || !programAvailable(argv[0])) {
    r.exit_code = 127;
    r.err = (argv.empty() ? std::string("(empty command)") : argv[0]) + ": not found on PATH";
    return r;
  }
  int out_fd[2], err_fd[2];
  if (::pipe(out_fd) != 0) throw Error("cannot create a pipe to run " + argv[0]);
  if (::pipe(err_fd) != 0) {
    ::close(out_fd[0]);
    ::close(out_fd[1]);
    throw Error("cannot create a pipe to run " + argv[0]);
  }
  auto a = cargs(argv);  // before fork
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot fork to run " + argv[0]);
  if (pid == 0) {
    ::dup2(out_fd[1], 1);
    ::dup2(err_fd[1], 2);
    ::close(out_fd[0]);
    ::close(out_fd[1]);
    ::close(err_fd[0]);
    ::close(err_fd[1]);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::execvp(a[0], a.data());
    _exit(127);
  }
  ::close(out_fd[1]);
  ::close(err_fd[1]);
  // Both pipes are drained together, so a child filling one of them cannot block.
  struct pollfd fds[2] = {{out_fd[0], POLLIN, 0}, {err_fd[0], POLLIN, 0}};
  std::string* sinks[2] = {&r.out, &r.err};
  int open_fds = 2;
  char buf[4096];
  while (open_fds > 0) {
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (int k = 0; k < 2; ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      const ssize_t n = ::read(fds[k].fd, buf, sizeof buf);
      if (n > 0) {
        if (sinks[k]->size() < max_bytes) sinks[k]->append(buf, static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open_fds;
      }
    }
  }
  for (auto& f : fds)
    if (f.fd >= 0) ::close(f.fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) break;
  }
  r.exit_code = decode(status);
  return r;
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
