#pragma once
// How runs are sent to a SLURM cluster: the `executor.slurm` block of a config. Small and
// self-validating; the job script itself is made in slurm_script.
#include <string>
#include <vector>

#include "src/util/option_table.h"

namespace bench {

struct SlurmOptions {
  std::string partition;            // empty: the cluster's default partition
  std::string time;                 // sbatch --time per task; empty: the runs' longest timeout + 10 min
  int cpus_per_task = 0;            // 0: the largest thread count a run declares, else 1
  std::string mem;                  // sbatch --mem per task ("8G"); empty: the cluster's default
  int max_parallel = 0;             // array throttle (--array=0-N%max_parallel); 0: none
  std::vector<std::string> sbatch;  // extra #SBATCH options, e.g. "--account=lab", "--qos=short"
  std::string job_name;             // empty: bench-NAME
  double poll_s = 5;                // seconds between squeue polls while following the job

  // Throws OptionError(key, message) for the first problem found.
  void validate() const;
  // The same problem as "key: message" (empty when the options are valid).
  std::string problem() const;
  // Key, default, range and doc of each option (`executor.slurm:`); problem() checks the values.
  static const OptionTable<SlurmOptions>& table();
};

}  // namespace bench
