#include "src/runner/run_matrix.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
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
                             {"versions", versions}, {"machine", machineInfo()}, {"repeats", cfg.repeats},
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

  res.total = 0;
  for (const auto& d : cfg.datasets)
    for (const auto& p : cfg.pipelines) res.total += p.runsOn(d.name) ? cfg.repeats : 0;
  int index = 0;
  const bool tty = ::isatty(2);
  for (int rep = 0; rep < cfg.repeats && !g_interrupt; ++rep) {
    for (const auto& d : cfg.datasets) {
      for (const auto& p : cfg.pipelines) {
        if (g_interrupt) break;
        if (!p.runsOn(d.name)) continue;
        ++index;
        CellSpec spec;
        spec.dataset = d;
        spec.pipeline = p;
        spec.repeat = rep;
        spec.seed = cfg.seed + static_cast<unsigned>(rep);
        spec.threads = p.threads > 0 ? p.threads : (cfg.threads > 0 ? cfg.threads : cores);
        spec.timeout = p.timeout > 0 ? p.timeout : cfg.timeout;
        spec.eval = cfg.eval;
        seeds.push_back({{"dataset", d.name}, {"pipeline", p.name}, {"repeat", rep}, {"seed", spec.seed}});
        const std::string dir = cellDir(cfg, d.name, p.name, rep);
        if (opt.resume && succeeded(dir)) {
          ++res.skipped;
          if (opt.progress) std::fprintf(stderr, "[%d/%d] %s: done before, skipped\n", index, res.total, spec.label().c_str());
          continue;
        }
        const auto t0 = std::chrono::steady_clock::now();
        std::size_t last_shown = static_cast<std::size_t>(-1);
        auto progress = [&](std::size_t done, std::size_t total) {
          if (!opt.progress || total == 0) return;
          const std::size_t decile = done * 10 / total;
          if (!tty && decile == last_shown) return;
          last_shown = decile;
          const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          std::fprintf(stderr, tty ? "\r[%d/%d] %s: frame %zu/%zu (%.0f s)   " : "[%d/%d] %s: frame %zu/%zu (%.0f s)\n", index,
                       res.total, spec.label().c_str(), done, total, s);
        };
        if (opt.progress) std::fprintf(stderr, "[%d/%d] %s: running\n", index, res.total, spec.label().c_str());
        const CellOutcome o = runCell(spec, dir, opt.exe, cfg.text, versions, &g_interrupt, progress);
        if (g_interrupt) break;
        ++res.ran;
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if (!o.ok) ++res.failed;
        if (opt.progress) {
          if (tty) std::fprintf(stderr, "\n");
          std::fprintf(stderr, "[%d/%d] %s: %s (%.1f s)\n", index, res.total, spec.label().c_str(),
                       o.ok ? "ok" : ("FAILED: " + o.error).c_str(), s);
        }
      }
    }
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
