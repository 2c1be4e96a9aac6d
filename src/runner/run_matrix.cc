#include "src/runner/run_matrix.h"

#include <signal.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <ctime>
#include <map>
#include <set>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/runner/executor.h"
#include "src/io/folder_lock.h"
#include "src/runner/identity.h"
#include "src/runner/requirements.h"
#include "src/runner/slurm_executor.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupt{false};
void onSignal(int) { g_interrupt = true; }

struct SignalGuard {  // SIGINT/SIGTERM set g_interrupt while the matrix runs
  struct sigaction old_int {
  }, old_term{};
  SignalGuard() {
    g_interrupt = false;
    struct sigaction sa {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
};
}  // namespace

namespace {
// RUN_DIR/stale/STAMP: where runs that no longer belong to the matrix go (never deleted).
class StaleFolder {
 public:
  explicit StaleFolder(const std::string& run_dir) : run_dir_(run_dir) {}
  // Moves RUN_DIR/runs/D/P/rep-K to RUN_DIR/stale/STAMP/runs/D/P/rep-K; returns the new place.
  std::string keep(const std::string& dir) {
    if (root_.empty()) {
      char stamp[32];
      const std::time_t t = std::time(nullptr);
      std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::gmtime(&t));
      root_ = (fs::path(run_dir_) / "stale" / stamp).string();
      for (int k = 2; fs::exists(root_); ++k) root_ = (fs::path(run_dir_) / "stale" / (std::string(stamp) + "-" + std::to_string(k))).string();
    }
    const fs::path to = fs::path(root_) / fs::relative(dir, run_dir_);
    fs::create_directories(to.parent_path());
    fs::rename(dir, to);
    return to.string();
  }
  bool used() const { return !root_.empty(); }
  const std::string& root() const { return root_; }

 private:
  std::string run_dir_, root_;
};

// Run folders under RUN_DIR/runs that are not among `planned` (a lowered `repeats:`, a pipeline
// or dataset taken out of the config): moved to stale/, so no table counts them.
int moveStrays(const std::string& run_dir, const std::vector<PlannedRun>& planned, StaleFolder& stale) {
  std::set<std::string> keep;
  for (const PlannedRun& r : planned) keep.insert(fs::path(r.dir).lexically_normal().string());
  std::vector<std::string> strays;
  for (const RunFolder& f : listRunFolders(run_dir))
    if (!keep.count(fs::path(f.path).lexically_normal().string())) strays.push_back(f.path);
  for (const std::string& s : strays) stale.keep(s);
  return static_cast<int>(strays.size());
}
}  // namespace

MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt, const TableWriter& write_tables) {
  MatrixResult res;
  const std::unique_ptr<Executor> exec = makeExecutor(opt.executor);
  ExecContext ctx;
  ctx.cfg = &cfg;
  ctx.exe = opt.exe;
  ctx.progress = opt.progress;
  ctx.interrupt = &g_interrupt;
  // Each pipeline as the config's check made it; each dataset read once. What the pipelines need
  // of the datasets there are already is checked before anything is locked, written or generated.
  const MatrixPipelines made = matrixPipelines(cfg);
  std::map<std::string, Dataset> loaded;
  std::map<std::string, std::string> unloadable;
  readDatasets(cfg, false, loaded, unloadable);
  checkRequirements(cfg, loaded, made, false);
  exec->preflight();  // before anything is written

  const std::string run_dir = cfg.runDir();
  const FolderLock lock(run_dir, "bench run " + cfg.file, opt.wait);
  const SignalGuard signals;
  writeFileAtomic((fs::path(run_dir) / "config.yaml").string(), cfg.text);

  // Datasets that have to be made (the synthetic one) are made once, before any run; then what
  // every dataset loads is fingerprinted, as part of each run's identity.
  for (const auto& d : cfg.datasets)
    if (d.type == "synthetic") {
      if (opt.progress) std::fprintf(stderr, "preparing synthetic dataset '%s' in %s\n", d.name.c_str(), d.path.c_str());
      prepareDataset(d);
    }
  readDatasets(cfg, true, loaded, unloadable);
  // What each pipeline needs of the generated datasets too (depth, one camera, a model), before
  // any run starts: one message naming every pair.
  checkRequirements(cfg, loaded, made, true);
  std::map<std::string, std::string> fingerprints;
  for (const auto& d : cfg.datasets) {
    const auto data = loaded.find(d.name);
    fingerprints[d.name] = data != loaded.end() ? datasetFingerprint(data->second) : unloadableFingerprint(unloadable.at(d.name));
  }
  const std::vector<PlannedRun> runs = planRuns(cfg, exec->defaultThreads(cfg), fingerprints);
  res.total = static_cast<int>(runs.size());
  ctx.total = res.total;

  // Which runs can stay: with --resume, a finished run of the same identity. A run of another
  // identity (changed params, dataset, evaluation, seed or binary) is moved to stale/, never
  // averaged in; so is every run folder the matrix no longer has.
  StaleFolder stale(run_dir);
  std::vector<PlannedRun> todo;
  for (const PlannedRun& r : runs) {
    const RunState st = runState(r.dir);
    const std::string change = st.exists ? identityChange(st.identity, runIdentity(r.spec)) : "";
    if (st.exists && st.readable && !change.empty()) {
      const std::string to = stale.keep(r.dir);
      if (opt.progress)
        std::fprintf(stderr, "[%d/%d] %s: made with other settings (changed: %s); kept in %s, runs again\n", r.index, res.total,
                     r.spec.label().c_str(), change.c_str(), to.c_str());
    } else if (opt.resume && st.ok) {
      ++res.skipped;
      if (opt.progress) std::fprintf(stderr, "[%d/%d] %s: done before, skipped\n", r.index, res.total, r.spec.label().c_str());
      continue;
    }
    todo.push_back(r);
  }
  const int strays = moveStrays(run_dir, runs, stale);
  if (strays > 0 && opt.progress)
    std::fprintf(stderr, "%d run folder%s not in this config (fewer repeats, or a dataset or pipeline taken out): moved to %s\n", strays,
                 strays == 1 ? "" : "s", stale.root().c_str());

  ctx.versions = matrixVersions(cfg, made);
  if (opt.reuse) {  // reference pipelines whose identity is unchanged: their recorded runs, put back
    std::vector<PlannedRun> run_now;
    for (const PlannedRun& r : todo) {
      const auto p = std::find_if(cfg.pipelines.begin(), cfg.pipelines.end(), [&](const PipelineSpec& s) { return s.name == r.spec.pipeline.name; });
      const std::string from = p != cfg.pipelines.end() && p->reuse && !fs::exists(r.dir)
                                   ? opt.reuse(r.spec.dataset.name, r.spec.pipeline.name, r.dir, runIdentity(r.spec), ctx.versions)
                                   : "";
      if (from.empty()) {
        run_now.push_back(r);
        continue;
      }
      ++res.reused;
      if (opt.progress)
        std::fprintf(stderr, "[%d/%d] %s: reused %s (same identity and tools)\n", r.index, res.total, r.spec.label().c_str(), from.c_str());
    }
    todo.swap(run_now);
  }
  nlohmann::json manifest = matrixManifest(cfg, ctx.versions, runs);
  manifest["executor"] = {{"type", exec->name()}};
  writeJsonFile((fs::path(run_dir) / "manifest.json").string(), manifest, 2);

  ctx.datasets = &loaded;  // each run's parent evaluates with these: read once, not again per run
  const ExecOutcome out = exec->execute(todo, ctx);
  res.ran = out.ran;
  res.failed = out.failed;
  res.interrupted = out.interrupted;
  res.complete = out.complete;
  res.message = out.message;
  res.aborted = out.aborted;
  manifest["executor"] = out.info;
  try {
    writeJsonFile((fs::path(run_dir) / "manifest.json").string(), manifest, 2);
    if (out.complete) write_tables(run_dir);
  } catch (const std::exception& e) {
    res.tables_error = std::string("the tables could not be written: ") + e.what();
  }
  return res;
}

MatrixResult collectRun(const std::string& run_dir, bool progress, const TableWriter& write_tables) {
  MatrixResult res;
  const FolderLock lock(run_dir, "bench collect", false);
  const fs::path slurm = fs::path(run_dir) / "slurm";
  if (!fs::exists(fs::path(run_dir) / "manifest.json")) throw Error(run_dir + ": not a run folder (no manifest.json; `bench run CONFIG` makes one)");
  nlohmann::json manifest = readJsonFile((fs::path(run_dir) / "manifest.json").string());
  std::vector<std::string> subs;
  if (fs::exists(slurm))
    for (const auto& e : fs::directory_iterator(slurm))
      if (e.is_directory() && startsWith(e.path().filename().string(), "submission-") && fs::exists(e.path() / "submission.json"))
        subs.push_back(e.path().string());
  // Oldest first: a later submission reruns what an earlier one left failed.
  std::sort(subs.begin(), subs.end(), [](const std::string& a, const std::string& b) {
    auto num = [](const std::string& s) { return std::stoi(s.substr(s.rfind('-') + 1)); };
    return num(a) < num(b);
  });
  nlohmann::json jobs = nlohmann::json::array();
  for (const std::string& s : subs) {
    SubmissionState st;
    try {
      st = finalizeSubmission(s, progress);
    } catch (const nlohmann::json::exception& e) {
      throw Error(s + ": the submission's files (submission.json, tasks.json) are damaged: " + jsonProblem(e));
    }
    res.ran += st.ok + st.failed;
    res.failed += st.failed;
    if (st.active > 0) {
      res.complete = false;
      res.message += "job " + st.job_id + ": " + std::to_string(st.active) + " tasks still active; ";
    }
    jobs.push_back({{"job_id", st.job_id}, {"submission", s}, {"overhead", st.report.value("overhead", nlohmann::json())}});
  }
  res.total = manifest.contains("seeds") && manifest["seeds"].is_array() ? static_cast<int>(manifest["seeds"].size()) : 0;
  if (!res.complete) {
    res.message += "the tables are written when every task has ended (bench collect " + run_dir + " again)";
    return res;
  }
  if (!subs.empty()) {
    manifest["executor"] = {{"type", "slurm"}, {"jobs", jobs}};
    writeJsonFile((fs::path(run_dir) / "manifest.json").string(), manifest, 2);
  }
  try {
    write_tables(run_dir);
  } catch (const std::exception& e) {
    res.tables_error = std::string("the tables could not be written: ") + e.what();
  }
  return res;
}

}  // namespace bench
