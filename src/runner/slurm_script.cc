#include "src/runner/slurm_script.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace bench {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string slurmTime(double seconds) {
  const long minutes = std::max(1L, static_cast<long>(std::ceil(seconds / 60.0 - 1e-9)));
  char b[48];
  if (minutes >= 24 * 60)
    std::snprintf(b, sizeof b, "%ld-%02ld:%02ld:00", minutes / (24 * 60), (minutes / 60) % 24, minutes % 60);
  else
    std::snprintf(b, sizeof b, "%02ld:%02ld:00", minutes / 60, minutes % 60);
  return b;
}

std::string slurmJobScript(const SlurmOptions& o, const SlurmJob& job) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# bench: one array task per run (" << job.tasks << " runs); written by `bench run --executor slurm`.\n"
    << "# Assumes a shared filesystem: the results folder, the datasets and the bench binary\n"
    << "# are at the same paths on every node.\n"
    << "#SBATCH --job-name=" << job.name << "\n"
    << "#SBATCH --array=0-" << (job.tasks - 1);
  if (o.max_parallel > 0) s << "%" << o.max_parallel;
  s << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --cpus-per-task=" << job.cpus << "\n"
    << "#SBATCH --time=" << job.time << "\n";
  if (!o.partition.empty()) s << "#SBATCH --partition=" << o.partition << "\n";
  if (!o.mem.empty()) s << "#SBATCH --mem=" << o.mem << "\n";
  s << "#SBATCH --output=" << job.submission_dir << "/logs/task-%a.out\n";
  for (const std::string& extra : o.sbatch) s << "#SBATCH " << extra << "\n";
  s << "set -eu\n"
    << "exec " << shellQuote(job.exe) << " _task " << shellQuote(job.submission_dir + "/tasks.json") << " \"$SLURM_ARRAY_TASK_ID\"\n";
  return s.str();
}

}  // namespace bench
