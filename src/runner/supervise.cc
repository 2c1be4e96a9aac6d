#include "src/runner/supervise.h"

#include <dirent.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <thread>

namespace bench {
namespace {
volatile sig_atomic_t g_stop = 0;
void onStop(int) { g_stop = 1; }

// Parent pid from /proc/PID/stat (the field after the command name, which may hold spaces).
pid_t parentOf(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s;
  std::getline(in, s);
  const std::size_t close = s.rfind(')');
  if (close == std::string::npos || close + 4 >= s.size()) return -1;
  char state = 0;
  int ppid = -1;
  if (std::sscanf(s.c_str() + close + 1, " %c %d", &state, &ppid) != 2) return -1;
  if (state == 'Z') return -1;  // a zombie needs reaping, not killing
  return ppid;
}

void reapAll() {
  while (::waitpid(-1, nullptr, WNOHANG) > 0) {
  }
}

// Sends `sig` to every descendant until none is left (or `seconds` passed); reaps as it goes.
void endDescendants(int sig, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (true) {
    reapAll();
    const std::vector<pid_t> d = descendantsOf(::getpid());
    if (d.empty()) return;
    if (std::chrono::steady_clock::now() > until) return;
    for (pid_t p : d) ::kill(p, sig);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}
}  // namespace

std::vector<pid_t> descendantsOf(pid_t root) {
  std::multimap<pid_t, pid_t> children;
  if (DIR* dir = ::opendir("/proc")) {
    while (const dirent* e = ::readdir(dir)) {
      char* end = nullptr;
      const long pid = std::strtol(e->d_name, &end, 10);
      if (!end || *end != '\0' || pid <= 0) continue;
      const pid_t pp = parentOf(static_cast<pid_t>(pid));
      if (pp > 0) children.emplace(pp, static_cast<pid_t>(pid));
    }
    ::closedir(dir);
  }
  std::vector<pid_t> out;
  std::vector<pid_t> frontier = {root};
  while (!frontier.empty()) {
    std::vector<pid_t> next;
    for (pid_t p : frontier) {
      auto range = children.equal_range(p);
      for (auto it = range.first; it != range.second; ++it) {
        out.push_back(it->second);
        next.push_back(it->second);
      }
    }
    frontier = std::move(next);
  }
  return out;
}

void superviseTree(const std::function<int()>& work) {
  ::prctl(PR_SET_CHILD_SUBREAPER, 1);
  struct sigaction sa {};
  sa.sa_handler = onStop;
  sigemptyset(&sa.sa_mask);
  for (int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &sa, nullptr);
  std::fflush(nullptr);
  const pid_t supervisor = ::getpid();
  const pid_t child = ::fork();
  if (child < 0) {
    std::fprintf(stderr, "error: cannot fork the run's worker process\n");
    std::exit(2);
  }
  if (child == 0) {
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    for (int s : {SIGTERM, SIGINT, SIGHUP}) ::sigaction(s, &dfl, nullptr);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != supervisor) _exit(125);
    const int rc = work();
    std::fflush(nullptr);
    _exit(rc);
  }
  int status = 0;
  bool child_done = false;
  while (!child_done && !g_stop) {
    int st = 0;
    const pid_t w = ::waitpid(-1, &st, 0);  // the worker, or an orphan handed to us
    if (w == child) {
      status = st;
      child_done = true;
    } else if (w < 0 && errno != EINTR) {
      break;
    }
  }
  if (g_stop) {  // told to stop: the tree gets a moment to end cleanly, then SIGKILL
    endDescendants(SIGTERM, 2.0);
    if (!child_done && ::waitpid(child, &status, WNOHANG) == child) child_done = true;
  }
  endDescendants(SIGKILL, 30.0);
  if (!child_done && ::waitpid(child, &status, 0) == child) child_done = true;
  reapAll();
  std::fflush(nullptr);
  if (!child_done) _exit(128 + SIGTERM);
  if (WIFSIGNALED(status)) {
    ::signal(WTERMSIG(status), SIG_DFL);
    ::raise(WTERMSIG(status));
  }
  _exit(WIFEXITED(status) ? WEXITSTATUS(status) : 2);
}

}  // namespace bench
