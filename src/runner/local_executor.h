#pragma once
// Runs on this machine: up to `jobs` isolated runs at once. A run starts only while the threads
// of the runs under way leave room for its own, so the cores are not oversubscribed.
#include "src/runner/executor.h"

namespace bench {

class LocalExecutor : public Executor {
 public:
  explicit LocalExecutor(int jobs) : jobs_(std::max(1, jobs)) {}
  std::string name() const override { return "local"; }
  int defaultThreads(const RunConfig& cfg) const override;
  std::string dryRun(const std::vector<PlannedRun>& todo, const ExecContext& ctx) const override;
  ExecOutcome execute(const std::vector<PlannedRun>& todo, const ExecContext& ctx) override;

 private:
  int jobs_;
};

}  // namespace bench
