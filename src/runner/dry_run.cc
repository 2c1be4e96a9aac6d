#include "src/runner/dry_run.h"

#include <map>
#include <vector>

#include "src/results/run_folder.h"
#include "src/runner/estimate.h"
#include "src/runner/executor.h"
#include "src/runner/requirements.h"

namespace bench {

std::string dryRunMatrix(const RunConfig& cfg, const RunOptions& opt) {
  const std::unique_ptr<Executor> exec = makeExecutor(opt.executor);
  const MatrixPipelines made = matrixPipelines(cfg);
  std::map<std::string, Dataset> loaded;
  std::map<std::string, std::string> unloadable;
  // Writes nothing, so no data is prepared and identities are not compared: a synthetic dataset
  // made before is read (else the run makes it).
  for (const bool synthetic : {false, true}) {
    readDatasets(cfg, synthetic, loaded, unloadable);
    checkRequirements(cfg, loaded, made, synthetic);
  }
  const std::vector<PlannedRun> runs = planRuns(cfg, exec->defaultThreads(cfg));
  std::vector<PlannedRun> todo;
  for (const PlannedRun& r : runs)
    if (!(opt.resume && runSucceeded(r.dir))) todo.push_back(r);
  ExecContext ctx;
  ctx.cfg = &cfg;
  ctx.exe = opt.exe;
  ctx.progress = opt.progress;
  ctx.total = static_cast<int>(runs.size());
  const int parallel = opt.executor.type == "local" ? opt.executor.jobs : opt.executor.slurm.max_parallel;
  return estimateText(estimateMatrix(runs, todo, parallel), cfg.repeats) + exec->dryRun(todo, ctx);
}

}  // namespace bench
