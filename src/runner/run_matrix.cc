#include "src/runner/run_matrix.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <thread>

#include "datasets/loaders/registry.h"
#include "pipelines/colmap/colmap_pipeline.h"
#include "src/io/atomic_file.h"
#include "src/report/summary.h"
#include "src/runner/run_cell.h"
#include "src/runner/versions.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupt{false};
void onSignal(int) { g_interrupt = true; }

bool succeeded(const std::string& dir) {
  const fs::path m = fs::path(dir) / "metrics.json";
  if (!fs::exists(m)) return false;
  try {
    return nlohmann::json::parse(readFile(m.string())).value("status", "") == "ok";
  } catch (const std::exception&) {
    return false;
  }
}

std::string hashText(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  char b[32];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}
}  // namespace

std::string cellDir(const RunConfig& c, const std::string& dataset, const std::string& pipeline, int repeat) {
  return (fs::path(c.runDir()) / "runs" / dataset / pipeline / ("rep-" + std::to_string(repeat))).string();
}

MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt) {
  MatrixResult res;
  g_interrupt = false;
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);

  const std::string run_dir = cfg.runDir();
  fs::create_directories(run_dir);
  writeFileAtomic((fs::path(run_dir) / "config.yaml").string(), cfg.text);

  nlohmann::json versions = harnessVersions();
  bool uses_colmap = false;
  for (const auto& p : cfg.pipelines) uses_colmap = uses_colmap || p.type == "colmap";
  if (uses_colmap) versions["colmap"] = colmapVersion();

  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  nlohmann::json manifest = {{"name", cfg.name}, {"config_file", cfg.file}, {"config_hash", hashText(cfg.text)},
                             {"versions", versions}, {"packages", packageVersions()}, {"machine", machineInfo()}, {"repeats", cfg.repeats},
                             {"evaluation", evalOptionsToJson(cfg.eval)}};
  for (const auto& d : cfg.datasets) manifest["datasets"].push_back(d.name);
  for (const auto& p : cfg.pipelines) manifest["pipelines"].push_back(p.name);
  nlohmann::json seeds = nlohmann::json::array();

  // Datasets that have to be made (the synthetic one) are made once, before any run.
  for (const auto& d : cfg.datasets) {
    if (d.type != "synthetic") continue;
    if (opt.progress) std::fprintf(stderr, "preparing synthetic dataset '%s' in %s\n", d.name.c_str(), d.path.c_str());
    prepareDataset(d);
  }

  // The cells, in config order (repeat, dataset, pipeline).
  struct Cell {
    CellSpec spec;
    std::string dir;
    int index;
  };
  std::vector<Cell> cells;
  const int jobs = std::max(1, opt.jobs);
  for (int rep = 0; rep < cfg.repeats; ++rep)
    for (const auto& d : cfg.datasets)
      for (const auto& p : cfg.pipelines) {
        if (!p.runsOn(d.name)) continue;
        Cell c;
        c.spec.dataset = d;
        c.spec.pipeline = p;
        c.spec.repeat = rep;
        c.spec.seed = cfg.seed + static_cast<unsigned>(rep);
        // With several runs at once, a run that declares no thread count gets its share of the cores.
        const int share = std::max(1, cores / jobs);
        c.spec.threads = p.threads > 0 ? p.threads : (cfg.threads > 0 ? cfg.threads : share);
        c.spec.timeout = p.timeout > 0 ? p.timeout : cfg.timeout;
        c.spec.eval = cfg.eval;
        c.dir = cellDir(cfg, d.name, p.name, rep);
        c.index = static_cast<int>(cells.size()) + 1;
        seeds.push_back({{"dataset", d.name}, {"pipeline", p.name}, {"repeat", rep}, {"seed", c.spec.seed}});
        cells.push_back(std::move(c));
      }
  res.total = static_cast<int>(cells.size());
  const bool tty = ::isatty(2) && jobs == 1;
  std::mutex mu;  // counters and stderr

  auto runOne = [&](const Cell& c) {
    const CellSpec& spec = c.spec;
    if (opt.resume && succeeded(c.dir)) {
      std::lock_guard<std::mutex> lock(mu);
      ++res.skipped;
      if (opt.progress) std::fprintf(stderr, "[%d/%d] %s: done before, skipped\n", c.index, res.total, spec.label().c_str());
      return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t last_shown = static_cast<std::size_t>(-1);
    auto progress = [&](std::size_t done, std::size_t total) {
      if (!opt.progress || total == 0) return;
      const std::size_t decile = done * 10 / total;
      if (!tty && decile == last_shown) return;
      last_shown = decile;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(mu);
      std::fprintf(stderr, tty ? "\r[%d/%d] %s: frame %zu/%zu (%.0f s)   " : "[%d/%d] %s: frame %zu/%zu (%.0f s)\n", c.index, res.total,
                   spec.label().c_str(), done, total, s);
    };
    if (opt.progress) {
      std::lock_guard<std::mutex> lock(mu);
      std::fprintf(stderr, "[%d/%d] %s: running\n", c.index, res.total, spec.label().c_str());
    }
    const CellOutcome o = runCell(spec, c.dir, opt.exe, cfg.text, versions, &g_interrupt, progress);
    if (g_interrupt) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(mu);
    ++res.ran;
    if (!o.ok) ++res.failed;
    if (opt.progress) {
      if (tty) std::fprintf(stderr, "\n");
      std::fprintf(stderr, "[%d/%d] %s: %s (%.1f s)\n", c.index, res.total, spec.label().c_str(), o.ok ? "ok" : ("FAILED: " + o.error).c_str(), s);
    }
  };

  if (jobs == 1) {
    for (const Cell& c : cells) {
      if (g_interrupt) break;
      runOne(c);
    }
  } else {
    // A pool of `jobs` workers; a run starts when the threads of the runs under way leave room
    // for its own (or when nothing else runs), so the machine is not oversubscribed.
    const int budget = std::max(cores, jobs);
    std::size_t next = 0;
    int busy_threads = 0;
    std::condition_variable cv;
    auto worker = [&] {
      while (true) {
        const Cell* c = nullptr;
        {
          std::unique_lock<std::mutex> lock(mu);
          cv.wait(lock, [&] {
            return g_interrupt || next >= cells.size() || busy_threads == 0 || busy_threads + cells[next].spec.threads <= budget;
          });
          if (g_interrupt || next >= cells.size()) return;
          c = &cells[next++];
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
    std::vector<std::thread> pool;
    for (int k = 0; k < jobs; ++k) pool.emplace_back(worker);
    // Wake the workers when an interrupt arrives (the signal handler cannot notify).
    std::atomic<bool> done{false};
    std::thread watcher([&] {
      while (!done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        if (g_interrupt) cv.notify_all();
      }
    });
    for (auto& t : pool) t.join();
    done = true;
    watcher.join();
  }
  res.interrupted = g_interrupt;
  manifest["seeds"] = seeds;
  writeFileAtomic((fs::path(run_dir) / "manifest.json").string(), manifest.dump(2) + "\n");
  writeSummary(run_dir);
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  return res;
}

}  // namespace bench
