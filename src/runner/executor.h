#pragma once
// Where the runs of a matrix execute: on this machine (local, up to N at once) or as one SLURM
// array job. Either way every run writes its folder exactly as runCell does; the matrix runner
// builds the tables from the folders afterwards.
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "datasets/dataset.h"
#include "src/config/config.h"
#include "src/runner/plan.h"

namespace bench {

struct ExecContext {
  const RunConfig* cfg = nullptr;
  std::string exe;  // the bench binary
  nlohmann::json versions;
  bool progress = true;
  int total = 0;  // runs in the matrix (for "[k/total]")
  const std::atomic<bool>* interrupt = nullptr;
  // The datasets as the matrix runner read them, by name: a run's parent evaluates with these
  // instead of reading its dataset again (a SLURM task, another process, reads its own).
  const std::map<std::string, Dataset>* datasets = nullptr;
};

struct ExecOutcome {
  int ran = 0, failed = 0;
  bool interrupted = false;
  bool aborted = false;                            // a run could not be recorded (disk full): no more were started
  bool complete = true;                            // every run ended: the tables can be built now
  nlohmann::json info = nlohmann::json::object();  // executor facts for the manifest
  std::string message;                             // for the user, when not complete
};

class Executor {
 public:
  virtual ~Executor() = default;
  virtual std::string name() const = 0;
  // Thread count of a run that declares none.
  virtual int defaultThreads(const RunConfig& cfg) const = 0;
  // Checks what the executor needs (tools, controller) before anything is written; throws.
  virtual void preflight() const {}
  // What execute would do, as text (the SLURM job script; the local run list), writing nothing.
  virtual std::string dryRun(const std::vector<PlannedRun>& todo, const ExecContext& ctx) const = 0;
  virtual ExecOutcome execute(const std::vector<PlannedRun>& todo, const ExecContext& ctx) = 0;
};

std::unique_ptr<Executor> makeExecutor(const ExecutorSpec& spec);

}  // namespace bench
