#include "src/config/slurm_options.h"

#include <regex>
#include <utility>

#include "src/util/text.h"

namespace bench {

const OptionTable<SlurmOptions>& SlurmOptions::table() {
  using O = SlurmOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .text("partition", &O::partition, "sbatch --partition (empty: the cluster's default)")
          .scalar("time", &O::time, "sbatch --time per run: MM, MM:SS, HH:MM:SS or D-HH:MM:SS (empty: the runs' longest timeout + 10 min)")
          .integer("cpus_per_task", &O::cpus_per_task, 0, 4096, "sbatch --cpus-per-task (0: the largest thread count a run declares, else 1)")
          .scalar("mem", &O::mem, "sbatch --mem per run, e.g. 8G or 4000 (empty: the cluster's default)")
          .integer("max_parallel", &O::max_parallel, 0, 1000000, "runs at once (the array's %N throttle; 0: no limit)")
          .texts("sbatch", &O::sbatch, "further sbatch options, each --name=value, e.g. [--account=lab, --qos=short]")
          .text("job_name", &O::job_name, "the job's name (empty: bench-NAME)")
          .number("poll_seconds", &O::poll_s, 0, 1e9, true, "seconds between squeue polls while following the job", "s");
  return t;
}

void SlurmOptions::validate() const {
  auto refuse = [](const char* key, const std::string& why) { throw OptionError(key, why); };
  // SLURM's time formats: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS.
  static const std::regex time_re(R"(^(\d+|\d+:\d{1,2}|\d+:\d{1,2}:\d{1,2}|\d+-\d+(:\d{1,2}){0,2})$)");
  static const std::regex mem_re(R"(^\d+[KMGT]?$)");
  static const std::regex word_re(R"(^[A-Za-z0-9_.,+-]+$)");
  // std::regex recurses per character: long values are refused before any regex sees them.
  for (const auto& [key, v] :
       {std::pair<const char*, const std::string*>{"partition", &partition}, {"time", &time}, {"mem", &mem}, {"job_name", &job_name}})
    if (v->size() > 200) refuse(key, "a value of " + std::to_string(v->size()) + " characters is too long");
  if (!partition.empty() && !std::regex_match(partition, word_re)) refuse("partition", "'" + clip(partition) + "' is not a partition name");
  if (!time.empty() && !std::regex_match(time, time_re)) refuse("time", "'" + clip(time) + "' is not a SLURM time (MM, MM:SS, HH:MM:SS, D-HH:MM:SS)");
  if (cpus_per_task < 0) refuse("cpus_per_task", "must be 0 (from the runs' threads) or more");
  if (!mem.empty() && !std::regex_match(mem, mem_re)) refuse("mem", "'" + clip(mem) + "' is not a SLURM memory size (e.g. 4000, 8G)");
  if (max_parallel < 0) refuse("max_parallel", "must be 0 (no limit) or more");
  if (!job_name.empty() && !std::regex_match(job_name, word_re)) refuse("job_name", "may hold only letters, digits and _ . , + -");
  if (!(poll_s > 0)) refuse("poll_seconds", "must be positive");
  for (const std::string& s : sbatch) {
    if (s.size() < 2 || s[0] != '-') refuse("sbatch", "'" + clip(s) + "' is not an sbatch option (write it as --name=value)");
    if (s.find_first_of("\n\r") != std::string::npos) refuse("sbatch", "an option may not span lines");
    if (s.rfind("--array", 0) == 0 || s.rfind("--output", 0) == 0 || s.rfind("--error", 0) == 0 || s.rfind("-a", 0) == 0)
      refuse("sbatch", "'" + clip(s) + "' is set by bench itself (array and log files)");
  }
}

std::string SlurmOptions::problem() const {
  try {
    validate();
  } catch (const OptionError& e) {
    return e.key() + ": " + e.what();
  }
  return "";
}

}  // namespace bench
