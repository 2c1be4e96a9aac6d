#include "src/runner/slurm_executor.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <thread>

#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/runner/run_cell.h"
#include "src/runner/slurm_accounting.h"
#include "src/runner/slurm_script.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

namespace {

double epochSeconds() { return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(); }

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  return s;
}

SlurmJob jobFor(const SlurmOptions& o, const std::vector<PlannedRun>& todo, const ExecContext& ctx, const std::string& submission_dir) {
  SlurmJob job;
  job.name = o.job_name.empty() ? "bench-" + ctx.cfg->name : o.job_name;
  job.submission_dir = submission_dir;
  job.exe = ctx.exe;
  job.tasks = static_cast<int>(todo.size());
  double longest = 0;
  int cpus = 1;
  for (const PlannedRun& r : todo) {
    longest = std::max(longest, r.spec.timeout);
    cpus = std::max(cpus, r.spec.threads);
  }
  job.cpus = o.cpus_per_task > 0 ? o.cpus_per_task : cpus;
  // The run's own timeout is enforced inside the task; SLURM's limit leaves room for evaluation.
  job.time = o.time.empty() ? slurmTime(longest + 600) : o.time;
  return job;
}

std::string nextSubmissionDir(const std::string& run_dir) {
  const fs::path base = fs::path(run_dir) / "slurm";
  for (int k = 1;; ++k) {
    const fs::path p = base / ("submission-" + std::to_string(k));
    if (!fs::exists(p) && !fs::exists(p.string() + ".partial")) return fs::absolute(p).lexically_normal().string();
  }
}

// Active tasks of a job, from squeue. Returns false when squeue could not answer.
bool activeTasks(const std::string& job_id, SlurmTasks& out, std::string& error) {
  const CommandOutput q = execCapture({"squeue", "-h", "-r", "-j", job_id, "-o", "%K|%T|%r"});
  if (q.exit_code != 0) {
    // A job the controller has already forgotten has no active task.
    if (q.err.find("Invalid job id") != std::string::npos) {
      out.clear();
      return true;
    }
    error = trimmed(q.err.empty() ? q.out : q.err);
    return false;
  }
  out = parseSqueue(q.out);
  return true;
}

// Final states, best source first: sacct (accounting), then scontrol (the controller's memory).
SlurmTasks endedTasks(const std::string& job_id) {
  const CommandOutput a = execCapture({"sacct", "-j", job_id, "-X", "-n", "-P", "-o", "JobID,State,ExitCode,Reason,Submit,Start,End"});
  if (a.exit_code == 0) {
    SlurmTasks t = parseSacct(a.out, job_id);
    if (!t.empty()) return t;
  }
  const CommandOutput c = execCapture({"scontrol", "-o", "show", "job", job_id});
  if (c.exit_code == 0) return parseScontrol(c.out, job_id);
  return {};
}

}  // namespace

int SlurmExecutor::defaultThreads(const RunConfig& cfg) const {
  if (o_.cpus_per_task > 0) return o_.cpus_per_task;
  int declared = cfg.threads;
  for (const auto& p : cfg.pipelines) declared = std::max(declared, p.threads);
  return std::max(1, declared);
}

void SlurmExecutor::preflight() const {
  for (const char* tool : {"sbatch", "squeue", "scontrol"})
    if (!programAvailable(tool))
      throw Error(std::string("the SLURM executor needs '") + tool +
                  "' on PATH (Debian: slurm-client, configured for your cluster), or use --executor local");
  const CommandOutput ping = execCapture({"scontrol", "ping"});
  if (ping.exit_code != 0 || ping.out.find("UP") == std::string::npos)
    throw Error("the SLURM controller does not answer (scontrol ping: " + trimmed(ping.out + ping.err) +
                "); nothing was submitted. Check SLURM_CONF and that slurmctld runs.");
}

std::string SlurmExecutor::dryRun(const std::vector<PlannedRun>& todo, const ExecContext& ctx) const {
  if (todo.empty()) return "# slurm executor: nothing to submit (every run succeeded before)\n";
  const std::string sub = nextSubmissionDir(ctx.cfg->runDir());
  std::string s = slurmJobScript(o_, jobFor(o_, todo, ctx, sub));
  s += "# array tasks (" + std::to_string(todo.size()) + " of " + std::to_string(ctx.total) + " runs):\n";
  for (std::size_t k = 0; k < todo.size(); ++k) s += "#   " + std::to_string(k) + ": " + todo[k].spec.label() + " -> " + todo[k].dir + "\n";
  return s;
}

ExecOutcome SlurmExecutor::execute(const std::vector<PlannedRun>& todo, const ExecContext& ctx) {
  ExecOutcome res;
  res.info = {{"type", "slurm"}};
  if (todo.empty()) return res;
  const std::string sub = nextSubmissionDir(ctx.cfg->runDir());
  const SlurmJob job = jobFor(o_, todo, ctx, sub);

  // The submission folder is built as .partial and only named when sbatch accepted the job, so a
  // rejected submission leaves nothing behind.
  const fs::path partial = sub + ".partial";
  fs::create_directories(partial / "logs");
  fs::create_directories(partial / "status");
  nlohmann::json tasks = {{"run_dir", fs::absolute(ctx.cfg->runDir()).lexically_normal().string()}, {"versions", ctx.versions}};
  for (const PlannedRun& r : todo)
    tasks["tasks"].push_back({{"dir", fs::absolute(r.dir).lexically_normal().string()}, {"label", r.spec.label()}, {"spec", r.spec.toJson()}});
  writeJsonFile((partial / "tasks.json").string(), tasks, 2);
  writeFileAtomic((partial / "job.sh").string(), slurmJobScript(o_, job));
  fs::rename(partial, sub);
  const double submitted_at = epochSeconds();
  const CommandOutput sb = execCapture({"sbatch", "--parsable", sub + "/job.sh"});
  const std::string reply = trimmed(sb.out);
  const std::string job_id = reply.substr(0, reply.find(';'));  // "ID" or "ID;CLUSTER"
  if (sb.exit_code != 0 || job_id.empty() || job_id.find_first_not_of("0123456789") != std::string::npos) {
    fs::remove_all(sub);
    throw Error("sbatch rejected the job (exit code " + std::to_string(sb.exit_code) + "): " + trimmed(sb.err + sb.out) +
                "; nothing was submitted, runs on disk are kept");
  }
  writeJsonFile(
      sub + "/submission.json",
      nlohmann::json({{"job_id", job_id}, {"submitted_at", submitted_at}, {"tasks", job.tasks}, {"cpus_per_task", job.cpus}, {"time", job.time}}));
  res.info["job_id"] = job_id;
  res.info["submission"] = sub;
  if (ctx.progress) std::fprintf(stderr, "slurm: submitted job %s, %d array tasks (%s)\n", job_id.c_str(), job.tasks, sub.c_str());

  // Follow the job until no task is active. The poll sleeps in small steps so Ctrl-C is prompt.
  int misses = 0;
  std::string last_line;
  while (true) {
    for (double slept = 0; slept < o_.poll_s; slept += 0.1) {
      if (ctx.interrupt && *ctx.interrupt) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    if (ctx.interrupt && *ctx.interrupt) {
      res.interrupted = true;
      res.complete = false;
      res.message = "job " + job_id + " keeps running on the cluster (scancel " + job_id + " stops it); `bench collect " + ctx.cfg->runDir() +
                    "` builds the tables when it has ended";
      return res;
    }
    SlurmTasks active;
    std::string error;
    if (!activeTasks(job_id, active, error)) {
      if (++misses >= 12) {
        res.complete = false;
        res.message = "lost contact with the SLURM controller (squeue: " + error + "); job " + job_id + " may still run: `bench collect " +
                      ctx.cfg->runDir() + "` builds the tables when it has ended";
        return res;
      }
      continue;
    }
    misses = 0;
    int pending = 0, running = 0;
    for (const auto& [k, t] : active) (t.state == "PENDING" ? pending : running)++;
    const int ended = job.tasks - pending - running;
    const std::string line = std::to_string(pending) + " pending, " + std::to_string(running) + " running, " + std::to_string(ended) + " of " +
                             std::to_string(job.tasks) + " ended";
    if (ctx.progress && line != last_line) std::fprintf(stderr, "slurm job %s: %s\n", job_id.c_str(), line.c_str());
    last_line = line;
    if (active.empty()) break;
  }
  const SubmissionState st = finalizeSubmission(sub, ctx.progress);
  res.ran = st.ok + st.failed;
  res.failed = st.failed;
  res.complete = st.active == 0;
  res.info["overhead"] = st.report.value("overhead", nlohmann::json());
  if (!res.complete) res.message = std::to_string(st.active) + " tasks still active; `bench collect " + ctx.cfg->runDir() + "` later";
  return res;
}

SubmissionState finalizeSubmission(const std::string& dir, bool progress) {
  SubmissionState st;
  st.dir = dir;
  const fs::path d(dir);
  const nlohmann::json sub = readJsonFile((d / "submission.json").string());
  const nlohmann::json tasks = readJsonFile((d / "tasks.json").string());
  st.job_id = sub.at("job_id").get<std::string>();
  const double submitted_at = sub.at("submitted_at").get<double>();
  st.tasks = static_cast<int>(tasks.at("tasks").size());
  const SlurmTasks states = endedTasks(st.job_id);
  std::vector<double> waits;
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < st.tasks; ++k) {
    const nlohmann::json& task = tasks["tasks"][k];
    const std::string run_dir = task.at("dir").get<std::string>();
    const fs::path status_path = d / "status" / (std::to_string(k) + ".json");
    nlohmann::json status = fs::exists(status_path) ? readJsonFile(status_path.string()) : nlohmann::json::object();
    const auto it = states.find(k);
    const SlurmTaskState state = it != states.end() ? it->second : SlurmTaskState{};
    nlohmann::json row = {{"task", k},
                          {"run", task.at("label")},
                          {"dir", run_dir},
                          {"state", state.state},
                          {"reason", state.reason},
                          {"exit_code", state.exit_code},
                          {"source", state.source}};
    if (status.contains("start")) {
      const double wait = status["start"].get<double>() - submitted_at;
      waits.push_back(wait);
      row["submit_to_start_s"] = wait;
    }
    if (status.contains("end")) {  // the task ran to its end and wrote its run folder itself
      const bool ok = status.value("ok", false);
      (ok ? st.ok : st.failed)++;
      row["result"] = ok ? "ok" : "failed";
    } else if (slurmStateActive(state.state)) {
      ++st.active;
      row["result"] = "active";
    } else {
      // SLURM ended the task before it could record its run (or it never started).
      const std::string why = state.state.empty() ? "SLURM: task " + std::to_string(k) + " of job " + st.job_id +
                                                        " ended without a result and without an "
                                                        "accounting record (see " +
                                                        (d / "logs").string() + ")"
                                                  : describeSlurmEnd(state);
      const std::string log = (d / "logs" / ("task-" + std::to_string(k) + ".out")).string();
      const CellSpec spec = CellSpec::fromJson(task.at("spec"));
      writeFailedRun(spec, run_dir, why, fs::exists(log) ? tailOfFile(log, 25) : "",
                     {{"slurm", {{"job_id", st.job_id}, {"task", k}, {"state", state.state}, {"reason", state.reason}}}});
      ++st.failed;
      row["result"] = "failed";
      row["error"] = why;
      if (progress) std::fprintf(stderr, "slurm: %s: FAILED: %s\n", task.at("label").get<std::string>().c_str(), why.c_str());
    }
    rows.push_back(row);
  }
  st.report = {{"job_id", st.job_id}, {"tasks", rows}, {"ok", st.ok}, {"failed", st.failed}, {"active", st.active}};
  if (!waits.empty()) {
    double sum = 0, mx = 0;
    for (double w : waits) {
      sum += w;
      mx = std::max(mx, w);
    }
    st.report["overhead"] = {{"submit_to_start_mean_s", sum / waits.size()}, {"submit_to_start_max_s", mx}, {"tasks_started", waits.size()}};
    if (progress)
      std::fprintf(stderr, "slurm job %s: submission to start %.2f s mean, %.2f s max over %zu tasks\n", st.job_id.c_str(), sum / waits.size(), mx,
                   waits.size());
  }
  writeJsonFile((d / "report.json").string(), st.report, 2);
  return st;
}

namespace {
std::atomic<bool> g_task_stop{false};
void onTaskSignal(int) { g_task_stop = true; }
}  // namespace

int slurmTaskMain(const std::string& tasks_file, int index) {
  const nlohmann::json tasks = readJsonFile(tasks_file);
  if (index < 0 || index >= static_cast<int>(tasks.at("tasks").size()))
    throw Error(tasks_file + ": no array task " + std::to_string(index) + " (" + std::to_string(tasks.at("tasks").size()) + " tasks)");
  const nlohmann::json& task = tasks["tasks"][index];
  const fs::path status_path = fs::path(tasks_file).parent_path() / "status" / (std::to_string(index) + ".json");
  char host[256] = {0};
  ::gethostname(host, sizeof host - 1);
  const char* job = std::getenv("SLURM_JOB_ID");
  nlohmann::json status = {{"start", epochSeconds()}, {"host", host}, {"slurm_job_id", job ? job : ""}};
  writeJsonFile(status_path.string(), status, 2);

  // SLURM signals the task (SIGTERM) at its time limit or on scancel: the run's process group is
  // stopped and its partial folder removed; the submitting side records the reason.
  struct sigaction sa {};
  sa.sa_handler = onTaskSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  char exe[4096] = {0};
  if (::readlink("/proc/self/exe", exe, sizeof exe - 1) <= 0) throw Error("cannot find the bench executable (/proc/self/exe)");
  const CellSpec spec = CellSpec::fromJson(task.at("spec"));
  const std::string run_dir = tasks.at("run_dir").get<std::string>();
  const std::string config_text = readFile((fs::path(run_dir) / "config.yaml").string());
  std::fprintf(stdout, "bench task %d: %s on %s\n", index, spec.label().c_str(), host);
  std::fflush(stdout);
  const CellOutcome o = runCell(spec, task.at("dir").get<std::string>(), exe, config_text, tasks.at("versions"), &g_task_stop, nullptr);
  if (g_task_stop) {
    std::fprintf(stdout, "bench task %d: stopped by a signal, run not recorded\n", index);
    return 143;
  }
  status["end"] = epochSeconds();
  status["ok"] = o.ok;
  if (!o.ok) status["error"] = o.error;
  writeJsonFile(status_path.string(), status, 2);
  std::fprintf(stdout, "bench task %d: %s\n", index, o.ok ? "ok" : ("FAILED: " + o.error).c_str());
  return o.ok ? 0 : 1;
}

}  // namespace bench
