#pragma once
// Runs the matrix as one SLURM array job (one task per run): writes the job script and task list
// under RUN_DIR/slurm/submission-K/, submits with sbatch, follows with squeue, and when every task
// has ended records the runs SLURM killed (time limit, memory, node failure) as failed runs with
// the reason from sacct (or scontrol when the cluster keeps no accounting).
//
// Shared-filesystem assumptions: the results folder, the datasets and the bench binary are at the
// same paths on the submitting machine and on every node.
#include "src/runner/executor.h"
#include "src/config/slurm_options.h"

namespace bench {

class SlurmExecutor : public Executor {
 public:
  explicit SlurmExecutor(SlurmOptions o) : o_(std::move(o)) {}
  std::string name() const override { return "slurm"; }
  int defaultThreads(const RunConfig& cfg) const override;
  void preflight() const override;
  std::string dryRun(const std::vector<PlannedRun>& todo, const ExecContext& ctx) const override;
  ExecOutcome execute(const std::vector<PlannedRun>& todo, const ExecContext& ctx) override;

 private:
  SlurmOptions o_;
};

// The state of one submission folder once SLURM is asked about it.
struct SubmissionState {
  std::string dir, job_id;
  int tasks = 0, ok = 0, failed = 0, active = 0;
  nlohmann::json report;  // per task: state, reason, run folder, submit-to-start seconds
};

// Asks SLURM about a submission's tasks; every ended task without its own result gets a failed
// run folder with SLURM's reason. Writes report.json into the submission folder.
SubmissionState finalizeSubmission(const std::string& submission_dir, bool progress);

// The child side of one array task: `bench _task TASKS.json INDEX`.
int slurmTaskMain(const std::string& tasks_file, int index);

}  // namespace bench
