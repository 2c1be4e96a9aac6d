#include "src/runner/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <fstream>

#include "src/util/error.h"

namespace bench {
namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

std::string ProcessResult::describe() const {
  if (interrupted) return "interrupted";
  if (timed_out) return "timed out after " + std::to_string(static_cast<long>(wall_s)) + " s";
  if (signal) return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  if (exit_code != 0) return "exited with code " + std::to_string(exit_code);
  return "ok";
}

ProcessResult runIsolated(const std::vector<std::string>& argv, const std::string& log_path, double timeout_s,
                          const std::function<void(const std::string&)>& on_line, const std::atomic<bool>* interrupt) {
  std::ofstream log(log_path, std::ios::app);
  if (!log) throw Error(log_path + ": cannot write the run log");
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw Error("cannot create a pipe for the run");
  // Everything the child needs is prepared before fork: after fork in a multi-threaded parent
  // (bench run --jobs) the child may only call async-signal-safe functions, so no allocation.
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const double start = now();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot fork the run process");
  if (pid == 0) {
    ::setpgid(0, 0);
    ::signal(SIGINT, SIG_DFL);
    ::signal(SIGTERM, SIG_DFL);
    ::dup2(fds[1], 1);
    ::dup2(fds[1], 2);
    const int devnull = ::open("/dev/null", O_RDONLY);
    if (devnull >= 0) ::dup2(devnull, 0);
    ::execv(args[0], args.data());
    const char msg[] = "cannot execute the run process\n";
    (void)!::write(2, msg, sizeof msg - 1);
    _exit(127);
  }
  ::setpgid(pid, pid);
  ::close(fds[1]);
  ::fcntl(fds[0], F_SETFL, O_NONBLOCK);

  ProcessResult r;
  std::string partial;
  auto drain = [&]() {
    char buf[8192];
    ssize_t n;
    while ((n = ::read(fds[0], buf, sizeof buf)) > 0) {
      log.write(buf, n);
      partial.append(buf, static_cast<std::size_t>(n));
      std::size_t nl;
      while ((nl = partial.find('\n')) != std::string::npos) {
        if (on_line) on_line(partial.substr(0, nl));
        partial.erase(0, nl + 1);
      }
    }
    log.flush();
  };
  int status = 0;
  struct rusage ru {};
  double kill_sent = 0;
  bool done = false;
  while (!done) {
    struct pollfd p {fds[0], POLLIN, 0};
    ::poll(&p, 1, 100);
    drain();
    const pid_t w = ::wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) {
      done = true;
      break;
    }
    const double t = now() - start;
    const bool stop_now = (timeout_s > 0 && t > timeout_s) || (interrupt && interrupt->load());
    if (stop_now && kill_sent == 0) {
      r.timed_out = !(interrupt && interrupt->load());
      r.interrupted = !r.timed_out;
      ::kill(-pid, SIGTERM);
      kill_sent = now();
    } else if (kill_sent > 0 && now() - kill_sent > 3.0) {
      ::kill(-pid, SIGKILL);
    }
  }
  ::kill(-pid, SIGKILL);  // stragglers the run left behind in its group
  drain();
  if (!partial.empty() && on_line) on_line(partial);
  ::close(fds[0]);
  r.wall_s = now() - start;
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace bench
