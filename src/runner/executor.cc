#include "src/runner/executor.h"

#include "src/runner/local_executor.h"
#include "src/runner/slurm_executor.h"
#include "src/util/error.h"

namespace bench {

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec) {
  if (spec.type == "local") return std::make_unique<LocalExecutor>(spec.jobs);
  if (spec.type == "slurm") {
    const std::string problem = spec.slurm.problem();
    if (!problem.empty()) throw Error("executor.slurm." + problem);
    return std::make_unique<SlurmExecutor>(spec.slurm);
  }
  throw Error("unknown executor '" + spec.type + "' (local, slurm)");
}

}  // namespace bench
