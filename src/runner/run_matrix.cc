#include "src/runner/run_matrix.h"

#include <signal.h>

#include <atomic>
#include <cstdio>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/report/summary.h"
#include "src/runner/executor.h"
#include "src/runner/local_executor.h"
#include "src/runner/slurm_executor.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_interrupt{false};
void onSignal(int) { g_interrupt = true; }

struct SignalGuard {  // SIGINT/SIGTERM set g_interrupt while the matrix runs
  struct sigaction old_int {}, old_term {};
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

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec) {
  if (spec.type == "local") return std::make_unique<LocalExecutor>(spec.jobs);
  if (spec.type == "slurm") {
    const std::string problem = spec.slurm.problem();
    if (!problem.empty()) throw Error("executor.slurm." + problem);
    return std::make_unique<SlurmExecutor>(spec.slurm);
  }
  throw Error("unknown executor '" + spec.type + "' (local, slurm)");
}

MatrixResult runMatrix(const RunConfig& cfg, const RunOptions& opt) {
  MatrixResult res;
  const std::unique_ptr<Executor> exec = makeExecutor(opt.executor);
  const std::vector<PlannedRun> runs = planRuns(cfg, exec->defaultThreads(cfg));
  res.total = static_cast<int>(runs.size());
  std::vector<PlannedRun> todo;
  for (const PlannedRun& r : runs) {
    if (opt.resume && runSucceeded(r.dir)) {
      ++res.skipped;
      if (opt.progress && !opt.dry_run)
        std::fprintf(stderr, "[%d/%d] %s: done before, skipped\n", r.index, res.total, r.spec.label().c_str());
      continue;
    }
    todo.push_back(r);
  }
  ExecContext ctx;
  ctx.cfg = &cfg;
  ctx.exe = opt.exe;
  ctx.progress = opt.progress;
  ctx.total = res.total;
  ctx.interrupt = &g_interrupt;
  if (opt.dry_run) {
    res.dry_run = exec->dryRun(todo, ctx);
    return res;
  }
  exec->preflight();  // before anything is written

  const SignalGuard signals;
  const std::string run_dir = cfg.runDir();
  fs::create_directories(run_dir);
  writeFileAtomic((fs::path(run_dir) / "config.yaml").string(), cfg.text);
  ctx.versions = matrixVersions(cfg);
  nlohmann::json manifest = matrixManifest(cfg, ctx.versions, runs);

  // Datasets that have to be made (the synthetic one) are made once, before any run.
  for (const auto& d : cfg.datasets) {
    if (d.type != "synthetic") continue;
    if (opt.progress) std::fprintf(stderr, "preparing synthetic dataset '%s' in %s\n", d.name.c_str(), d.path.c_str());
    prepareDataset(d);
  }
  manifest["executor"] = {{"type", exec->name()}};
  writeFileAtomic((fs::path(run_dir) / "manifest.json").string(), manifest.dump(2) + "\n");

  const ExecOutcome out = exec->execute(todo, ctx);
  res.ran = out.ran;
  res.failed = out.failed;
  res.interrupted = out.interrupted;
  res.complete = out.complete;
  res.message = out.message;
  manifest["executor"] = out.info;
  writeFileAtomic((fs::path(run_dir) / "manifest.json").string(), manifest.dump(2) + "\n");
  if (out.complete) writeSummary(run_dir);
  return res;
}

MatrixResult collectRun(const std::string& run_dir, bool progress) {
  MatrixResult res;
  const fs::path slurm = fs::path(run_dir) / "slurm";
  if (!fs::exists(fs::path(run_dir) / "manifest.json"))
    throw Error(run_dir + ": not a run folder (no manifest.json; `bench run CONFIG` makes one)");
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
    const SubmissionState st = finalizeSubmission(s, progress);
    res.ran += st.ok + st.failed;
    res.failed += st.failed;
    if (st.active > 0) {
      res.complete = false;
      res.message += "job " + st.job_id + ": " + std::to_string(st.active) + " tasks still active; ";
    }
    jobs.push_back({{"job_id", st.job_id}, {"submission", s}, {"overhead", st.report.value("overhead", nlohmann::json())}});
  }
  res.total = static_cast<int>(manifest.value("seeds", nlohmann::json::array()).size());
  if (!res.complete) {
    res.message += "the tables are written when every task has ended (bench collect " + run_dir + " again)";
    return res;
  }
  if (!subs.empty()) {
    manifest["executor"] = {{"type", "slurm"}, {"jobs", jobs}};
    writeFileAtomic((fs::path(run_dir) / "manifest.json").string(), manifest.dump(2) + "\n");
  }
  writeSummary(run_dir);
  return res;
}

}  // namespace bench
