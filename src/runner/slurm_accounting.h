#pragma once
// What SLURM says about the tasks of an array job, parsed from the text of its tools (pure; the
// commands are run by the SLURM executor). Sources, best first: sacct (needs accounting, i.e.
// slurmdbd), scontrol show job (the controller's memory, MinJobAge), squeue (active tasks only).
#include <map>
#include <string>
#include <vector>

namespace bench {

struct SlurmTaskState {
  std::string state;               // COMPLETED, FAILED, TIMEOUT, OUT_OF_MEMORY, NODE_FAIL, CANCELLED, PENDING, RUNNING, ...
  std::string reason;              // SLURM's reason field ("None", "TimeLimit", "Resources", ...)
  std::string exit_code;           // "0:0", "1:0", "0:15"
  std::string submit, start, end;  // as SLURM prints them
  std::string source;              // "sacct", "scontrol", "squeue"
};

using SlurmTasks = std::map<int, SlurmTaskState>;  // by array task index

// sacct -j JOB -X -n -P -o JobID,State,ExitCode,Reason,Submit,Start,End
SlurmTasks parseSacct(const std::string& text, const std::string& job_id);
// scontrol -o show job JOB
SlurmTasks parseScontrol(const std::string& text, const std::string& job_id);
// squeue -h -r -j JOB -o %K|%T|%r
SlurmTasks parseSqueue(const std::string& text);

// Task indices of an array expression: "4", "[5-7]", "[1,3,5-7%2]", "5-7%2".
std::vector<int> expandArrayTasks(const std::string& expr);

bool slurmStateActive(const std::string& state);    // pending, running, or about to end
bool slurmStateFinished(const std::string& state);  // ended, one way or another

// A failed run's error for a task SLURM ended: "SLURM TIMEOUT: ...".
std::string describeSlurmEnd(const SlurmTaskState& t);

}  // namespace bench
