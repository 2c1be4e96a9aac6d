#pragma once
// The sbatch array job: one array task per run. Pure text generation (tested against golden text).
#include <string>

#include "src/config/slurm_options.h"

namespace bench {

struct SlurmJob {
  std::string name;            // --job-name
  std::string submission_dir;  // RUN_DIR/slurm/submission-K: tasks.json, job.sh, logs/
  std::string exe;             // the bench binary every node runs
  int tasks = 0;               // array tasks 0 .. tasks-1
  int cpus = 1;                // --cpus-per-task
  std::string time;            // --time
};

// The job script. Every path in it must be the same on every node (a shared filesystem).
std::string slurmJobScript(const SlurmOptions& o, const SlurmJob& job);

// "01:10:00" for a number of seconds, rounded up to whole minutes (SLURM's granularity).
std::string slurmTime(double seconds);

// A word quoted for sh.
std::string shellQuote(const std::string& s);

}  // namespace bench
