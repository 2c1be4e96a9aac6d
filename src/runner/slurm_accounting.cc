#include "src/runner/slurm_accounting.h"

#include <map>
#include <set>
#include <sstream>
#include <vector>

namespace bench {
namespace {

std::string firstWord(const std::string& s) {
  const std::size_t e = s.find(' ');
  return e == std::string::npos ? s : s.substr(0, e);
}

std::vector<std::string> splitBy(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

bool allDigits(const std::string& s) { return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos; }

}  // namespace

std::vector<int> expandArrayTasks(const std::string& expr_in) {
  std::string e = expr_in;
  if (!e.empty() && e.front() == '[') e = e.substr(1);
  if (!e.empty() && e.back() == ']') e.pop_back();
  const std::size_t pct = e.find('%');
  if (pct != std::string::npos) e = e.substr(0, pct);
  std::vector<int> out;
  for (const std::string& part : splitBy(e, ',')) {
    const std::size_t dash = part.find('-');
    if (dash == std::string::npos) {
      if (allDigits(part)) out.push_back(std::stoi(part));
      continue;
    }
    const std::string a = part.substr(0, dash), b = part.substr(dash + 1);
    if (!allDigits(a) || !allDigits(b)) continue;
    for (int k = std::stoi(a); k <= std::stoi(b); ++k) out.push_back(k);
  }
  return out;
}

SlurmTasks parseSacct(const std::string& text, const std::string& job_id) {
  SlurmTasks out;
  for (const std::string& line : splitBy(text, '\n')) {
    const std::vector<std::string> f = splitBy(line, '|');
    if (f.size() < 7) continue;
    // JobID is JOB_TASK for one task, JOB_[a-b] for tasks not started yet; steps (JOB_TASK.batch) are skipped.
    const std::string prefix = job_id + "_";
    if (f[0].rfind(prefix, 0) != 0 || f[0].find('.') != std::string::npos) continue;
    SlurmTaskState t;
    t.state = firstWord(f[1]);
    t.exit_code = f[2];
    t.reason = f[3];
    t.submit = f[4];
    t.start = f[5];
    t.end = f[6];
    t.source = "sacct";
    for (int k : expandArrayTasks(f[0].substr(prefix.size()))) out[k] = t;
  }
  return out;
}

SlurmTasks parseScontrol(const std::string& text, const std::string& job_id) {
  SlurmTasks out;
  for (const std::string& line : splitBy(text, '\n')) {
    std::map<std::string, std::string> kv;
    std::istringstream ss(line);
    std::string tok;
    while (ss >> tok) {
      const std::size_t eq = tok.find('=');
      if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
    }
    if (kv["ArrayJobId"] != job_id || kv["ArrayTaskId"].empty()) continue;
    SlurmTaskState t;
    t.state = kv["JobState"];
    t.reason = kv["Reason"];
    t.exit_code = kv["ExitCode"];
    t.submit = kv["SubmitTime"];
    t.start = kv["StartTime"];
    t.end = kv["EndTime"];
    t.source = "scontrol";
    for (int k : expandArrayTasks(kv["ArrayTaskId"])) out[k] = t;
  }
  return out;
}

SlurmTasks parseSqueue(const std::string& text) {
  SlurmTasks out;
  for (const std::string& line : splitBy(text, '\n')) {
    const std::vector<std::string> f = splitBy(line, '|');
    if (f.size() < 3) continue;
    SlurmTaskState t;
    t.state = firstWord(f[1]);
    t.reason = f[2];
    t.source = "squeue";
    for (int k : expandArrayTasks(f[0])) out[k] = t;
  }
  return out;
}

bool slurmStateActive(const std::string& s) {
  static const std::set<std::string> active = {"PENDING",   "RUNNING",   "CONFIGURING",   "COMPLETING",  "REQUEUED",     "RESIZING", "SUSPENDED",
                                               "STAGE_OUT", "SIGNALING", "RESV_DEL_HOLD", "REQUEUE_FED", "REQUEUE_HOLD", "STOPPED"};
  return active.count(s) > 0;
}

bool slurmStateFinished(const std::string& s) { return !s.empty() && !slurmStateActive(s); }

std::string describeSlurmEnd(const SlurmTaskState& t) {
  static const std::map<std::string, std::string> whys = {{"TIMEOUT", "the task ran into its time limit"},
                                                          {"OUT_OF_MEMORY", "the task ran out of its memory allocation"},
                                                          {"NODE_FAIL", "its node failed"},
                                                          {"CANCELLED", "the task was cancelled"},
                                                          {"PREEMPTED", "the task was preempted"},
                                                          {"BOOT_FAIL", "its node failed to boot"},
                                                          {"DEADLINE", "the task missed its deadline"},
                                                          {"FAILED", "the task failed"}};
  const auto w = whys.find(t.state);
  const std::string why = w != whys.end() ? w->second : "the task ended";
  std::string s = "SLURM " + t.state + ": " + why;
  std::vector<std::string> details;
  if (!t.reason.empty() && t.reason != "None") details.push_back("reason " + t.reason);
  if (!t.exit_code.empty() && t.exit_code != "0:0") details.push_back("exit code " + t.exit_code);
  if (!t.source.empty()) details.push_back("from " + t.source);
  if (!details.empty()) {
    s += " (";
    for (std::size_t i = 0; i < details.size(); ++i) s += (i ? ", " : "") + details[i];
    s += ")";
  }
  return s;
}

}  // namespace bench
