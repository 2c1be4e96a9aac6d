#include "src/runner/process.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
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

// What the run prints, kept bounded: the log holds the first kLogHead bytes and the last
// kLogTail bytes (with a note of how much was left out between), and a line longer than
// kMaxLine is cut. Work is linear in the bytes read, whatever the output looks like.
constexpr std::size_t kLogHead = 8u << 20, kLogTail = 1u << 20, kMaxLine = 4096;

class OutputCapture {
 public:
  OutputCapture(std::ofstream& log, const std::function<void(const std::string&)>& on_line) : log_(log), on_line_(on_line) {}

  void feed(const char* buf, std::size_t n) {
    total_ += n;
    if (head_ < kLogHead) {
      const std::size_t k = std::min(n, kLogHead - head_);
      log_.write(buf, static_cast<std::streamsize>(k));
      head_ += k;
      tail_.append(buf + k, n - k);
    } else {
      tail_.append(buf, n);
    }
    if (tail_.size() > 2 * kLogTail) tail_.erase(0, tail_.size() - kLogTail);  // amortised linear
    for (std::size_t i = 0; i < n; ++i) {
      const char c = buf[i];
      if (c == '\n') {
        emit();
      } else if (line_.size() < kMaxLine) {
        line_.push_back(c);
      } else {
        ++cut_;
      }
    }
  }

  void finish() {
    if (!line_.empty() || cut_) emit();
    if (total_ > head_) {
      const std::size_t keep = std::min(tail_.size(), kLogTail);
      const std::size_t left_out = total_ - head_ - keep;
      if (left_out > 0) log_ << "\n[bench: " << left_out << " bytes of output left out here; the last " << keep << " follow]\n";
      log_.write(tail_.data() + (tail_.size() - keep), static_cast<std::streamsize>(keep));
    }
    log_.flush();
  }

 private:
  void emit() {
    if (cut_) line_ += " [bench: line cut, " + std::to_string(cut_) + " more bytes]";
    if (on_line_) on_line_(line_);
    line_.clear();
    cut_ = 0;
  }
  std::ofstream& log_;
  const std::function<void(const std::string&)>& on_line_;
  std::size_t total_ = 0, head_ = 0, cut_ = 0;
  std::string tail_, line_;
};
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
  const pid_t parent = ::getpid();
  const double start = now();
  const pid_t pid = ::fork();
  if (pid < 0) throw Error("cannot fork the run process");
  if (pid == 0) {
    ::setpgid(0, 0);
    // When bench dies (even by SIGKILL) the run is told to stop: `bench _cell` then ends its
    // whole process tree (src/runner/supervise.h).
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) _exit(125);  // bench died before the line above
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
  OutputCapture capture(log, on_line);
  // At most ~4 MiB per pass, so a run that floods its output still meets its timeout.
  auto drain = [&](std::size_t max_bytes) {
    char buf[65536];
    std::size_t got = 0;
    ssize_t n;
    while (got < max_bytes && (n = ::read(fds[0], buf, sizeof buf)) > 0) {
      capture.feed(buf, static_cast<std::size_t>(n));
      got += static_cast<std::size_t>(n);
    }
  };
  int status = 0;
  struct rusage ru {};
  double kill_sent = 0;
  while (true) {
    struct pollfd p {
      fds[0], POLLIN, 0
    };
    ::poll(&p, 1, 100);
    drain(4u << 20);
    const pid_t w = ::wait4(pid, &status, WNOHANG, &ru);
    if (w == pid) break;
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
  // What is still in the pipe; a descendant that escaped the group may hold it open, so this is
  // bounded too.
  drain(16u << 20);
  capture.finish();
  ::close(fds[0]);
  r.wall_s = now() - start;
  r.cpu_s = static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) + 1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
  r.peak_rss_mb = static_cast<double>(ru.ru_maxrss) / 1024.0;
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  return r;
}

}  // namespace bench
