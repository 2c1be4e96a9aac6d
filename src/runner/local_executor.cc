#include "src/runner/local_executor.h"

#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <sstream>
#include <system_error>
#include <thread>

#include "src/runner/run_cell.h"
#include "src/util/parallel.h"

namespace bench {

namespace {
int machineCores() { return resolveThreads(0); }
}  // namespace

int LocalExecutor::defaultThreads(const RunConfig&) const { return std::max(1, machineCores() / jobs_); }

std::string LocalExecutor::dryRun(const std::vector<PlannedRun>& todo, const ExecContext& ctx) const {
  std::ostringstream s;
  s << "# local executor: " << todo.size() << " of " << ctx.total << " runs, up to " << jobs_ << " at once on " << machineCores() << " cores\n";
  for (const PlannedRun& r : todo)
    s << "[" << r.index << "/" << ctx.total << "] " << r.spec.label() << "  threads " << r.spec.threads << "  timeout " << r.spec.timeout << " s  -> "
      << r.dir << "\n";
  return s.str();
}

ExecOutcome LocalExecutor::execute(const std::vector<PlannedRun>& todo, const ExecContext& ctx) {
  ExecOutcome res;
  res.info = {{"type", "local"}, {"jobs", jobs_}, {"cores", machineCores()}};
  const bool tty = ::isatty(2) && jobs_ == 1;
  std::mutex mu;  // counters and stderr
  auto interrupted = [&] { return ctx.interrupt && ctx.interrupt->load(); };
  std::atomic<bool> abort{false};  // a run could not be recorded: start no more
  auto stopping = [&] { return interrupted() || abort.load(); };

  auto runOne = [&](const PlannedRun& c) {
    const CellSpec& spec = c.spec;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t last_shown = static_cast<std::size_t>(-1);
    auto progress = [&](std::size_t done, std::size_t total) {
      if (!ctx.progress || total == 0) return;
      const std::size_t decile = done * 10 / total;
      if (!tty && decile == last_shown) return;
      last_shown = decile;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(mu);
      std::fprintf(stderr, tty ? "\r[%d/%d] %s: frame %zu/%zu (%.0f s)   " : "[%d/%d] %s: frame %zu/%zu (%.0f s)\n", c.index, ctx.total,
                   spec.label().c_str(), done, total, s);
    };
    if (ctx.progress) {
      std::lock_guard<std::mutex> lock(mu);
      std::fprintf(stderr, "[%d/%d] %s: running\n", c.index, ctx.total, spec.label().c_str());
    }
    const Dataset* data = nullptr;
    if (ctx.datasets)
      if (const auto it = ctx.datasets->find(spec.dataset.name); it != ctx.datasets->end()) data = &it->second;
    const CellOutcome o = runCell(spec, c.dir, ctx.exe, ctx.cfg->text, ctx.versions, ctx.interrupt, progress, data);
    if (interrupted()) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mu);
    ++res.ran;
    if (!o.ok) ++res.failed;
    if (o.fatal && !abort.exchange(true)) {
      res.aborted = true;
      res.message = c.spec.label() + ": " + o.error;
    }
    if (ctx.progress) {
      if (tty) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "[%d/%d] %s: %s (%.1f s)%s\n", c.index, ctx.total, spec.label().c_str(), o.ok ? "ok" : ("FAILED: " + o.error).c_str(), s,
                   o.fatal ? "; no more runs are started" : "");
    }
  };

  if (jobs_ == 1) {
    for (const PlannedRun& c : todo) {
      if (stopping()) break;
      runOne(c);
    }
  } else {
    // A pool of `jobs` workers; a run starts when the threads of the runs under way leave room
    // for its own (or when nothing else runs).
    const int budget = std::max(machineCores(), jobs_);
    std::size_t next = 0;
    int busy_threads = 0;
    std::condition_variable cv;
    auto worker = [&] {
      while (true) {
        const PlannedRun* c = nullptr;
        {
          std::unique_lock<std::mutex> lock(mu);
          cv.wait(lock, [&] { return stopping() || next >= todo.size() || busy_threads == 0 || busy_threads + todo[next].spec.threads <= budget; });
          if (stopping() || next >= todo.size()) return;
          c = &todo[next++];
          busy_threads += c->spec.threads;
        }
        runOne(*c);
        {
          std::lock_guard<std::mutex> lock(mu);
          busy_threads -= c->spec.threads;
        }
        cv.notify_all();
      }
    };
    // Wake the workers when an interrupt arrives (a signal handler cannot notify).
    std::atomic<bool> done{false};
    std::thread watcher;
    try {
      watcher = std::thread([&] {
        while (!done) {
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
          if (stopping()) cv.notify_all();
        }
      });
    } catch (const std::system_error&) {
      // no watcher: an interrupt is then noticed when the next run ends
    }
    runWorkers(jobs_, worker);
    done = true;
    if (watcher.joinable()) watcher.join();
  }
  res.interrupted = interrupted();
  res.complete = true;  // an interrupted local matrix still gets its tables (of the finished runs)
  return res;
}

}  // namespace bench
