// The SLURM executor without a cluster: the job script (golden text), the options' validation
// and config errors, parsing of sacct/scontrol/squeue output, and the merge of task folders into
// tables with stand-in SLURM tools (a fake sbatch that runs task 0 and "loses" task 1 to its time
// limit, a fake sacct that says so). The real single-node cluster is tests/slurm/test_slurm_cluster.sh.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <thread>

#include <filesystem>
#include <fstream>

#include "datasets/synthetic/generator.h"
#include "src/config/config.h"
#include "src/core/evaluate.h"
#include "src/io/trajectory_io.h"
#include "src/runner/slurm_accounting.h"
#include "src/runner/slurm_script.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

TEST(SlurmScript, GoldenText) {
  SlurmOptions o;
  o.partition = "gpu";
  o.mem = "8G";
  o.max_parallel = 4;
  o.sbatch = {"--account=lab", "--qos=short"};
  SlurmJob job;
  job.name = "bench-nightly";
  job.submission_dir = "/shared/results/nightly/slurm/submission-1";
  job.exe = "/opt/bench/bin/bench";
  job.tasks = 36;
  job.cpus = 2;
  job.time = slurmTime(3600 + 600);
  EXPECT_EQ(slurmJobScript(o, job),
            "#!/bin/bash\n"
            "# bench: one array task per run (36 runs); written by `bench run --executor slurm`.\n"
            "# Assumes a shared filesystem: the results folder, the datasets and the bench binary\n"
            "# are at the same paths on every node.\n"
            "#SBATCH --job-name=bench-nightly\n"
            "#SBATCH --array=0-35%4\n"
            "#SBATCH --ntasks=1\n"
            "#SBATCH --cpus-per-task=2\n"
            "#SBATCH --time=01:10:00\n"
            "#SBATCH --partition=gpu\n"
            "#SBATCH --mem=8G\n"
            "#SBATCH --output=/shared/results/nightly/slurm/submission-1/logs/task-%a.out\n"
            "#SBATCH --account=lab\n"
            "#SBATCH --qos=short\n"
            "set -eu\n"
            "exec '/opt/bench/bin/bench' _task '/shared/results/nightly/slurm/submission-1/tasks.json' \"$SLURM_ARRAY_TASK_ID\"\n");
}

TEST(SlurmScript, TimesAndQuoting) {
  EXPECT_EQ(slurmTime(1), "00:01:00");
  EXPECT_EQ(slurmTime(60), "00:01:00");
  EXPECT_EQ(slurmTime(61), "00:02:00");
  EXPECT_EQ(slurmTime(2 * 86400 + 3 * 3600), "2-03:00:00");
  EXPECT_EQ(shellQuote("/a b/it's"), "'/a b/it'\\''s'");
}

TEST(SlurmOptions, Validation) {
  SlurmOptions o;
  EXPECT_EQ(o.problem(), "");
  o.time = "1:00:00";
  EXPECT_EQ(o.problem(), "");
  o.time = "2-12";
  EXPECT_EQ(o.problem(), "");
  o.time = "an hour";
  EXPECT_NE(o.problem().find("time:"), std::string::npos);
  o.time.clear();
  o.mem = "8 GB";
  EXPECT_NE(o.problem().find("mem:"), std::string::npos);
  o.mem = "8G";
  o.sbatch = {"--array=0-3"};
  EXPECT_NE(o.problem().find("set by bench"), std::string::npos);
  o.sbatch = {"account=lab"};
  EXPECT_NE(o.problem().find("not an sbatch option"), std::string::npos);
}

TEST(SlurmOptions, ConfigErrorsNameKeyAndLine) {
  const std::string base = "name: t\ndatasets:\n  - {name: s, type: synthetic, path: /tmp/x}\npipelines:\n  - {name: r, type: rgbd}\nexecutor:\n";
  auto err = [&](const std::string& tail) { return errorOf([&] { parseConfig(base + tail, "c.yaml"); }); };
  EXPECT_NE(err("  type: pbs\n").find("c.yaml:7: executor.type: unknown executor 'pbs'"), std::string::npos) << err("  type: pbs\n");
  const std::string t = "  slurm:\n    partition: p\n    time: soon\n";
  EXPECT_NE(err(t).find("c.yaml:9: executor.slurm.time: 'soon' is not a SLURM time"), std::string::npos) << err(t);
  const std::string k = "  slurm:\n    cpus: 4\n";
  EXPECT_NE(err(k).find("c.yaml:8: executor.slurm.cpus: unknown key"), std::string::npos) << err(k);
  const RunConfig c = parseConfig(base + "  type: slurm\n  slurm: {partition: long, sbatch: [--account=lab], poll_seconds: 2}\n", "c.yaml");
  EXPECT_EQ(c.executor.type, "slurm");
  EXPECT_EQ(c.executor.slurm.partition, "long");
  ASSERT_EQ(c.executor.slurm.sbatch.size(), 1u);
  EXPECT_DOUBLE_EQ(c.executor.slurm.poll_s, 2);
  // The options' table (SlurmOptions::table): ranges name the key, a whole number is a time or a
  // memory size as written, a list must hold strings.
  const std::string cpus = "  slurm:\n    cpus_per_task: -1\n";
  EXPECT_NE(err(cpus).find("c.yaml:8: executor.slurm.cpus_per_task: cpus_per_task must be between 0 and 4096, not -1"), std::string::npos)
      << err(cpus);
  const std::string list = "  slurm:\n    sbatch: [3]\n";
  EXPECT_NE(err(list).find("c.yaml:8: executor.slurm.sbatch: must be a list of strings"), std::string::npos) << err(list);
  const std::string jobs = "  jobs: 100000\n";
  EXPECT_NE(err(jobs).find("c.yaml:7: executor.jobs: jobs must be between 1 and 4096"), std::string::npos) << err(jobs);
  const RunConfig n = parseConfig(base + "  type: slurm\n  slurm: {time: 10, mem: 8000}\n", "c.yaml");
  EXPECT_EQ(n.executor.slurm.time, "10");
  EXPECT_EQ(n.executor.slurm.mem, "8000");
}

TEST(SlurmAccounting, ArrayExpressions) {
  EXPECT_EQ(expandArrayTasks("4"), std::vector<int>({4}));
  EXPECT_EQ(expandArrayTasks("[5-7]"), std::vector<int>({5, 6, 7}));
  EXPECT_EQ(expandArrayTasks("[1,3,5-6%2]"), std::vector<int>({1, 3, 5, 6}));
  EXPECT_EQ(expandArrayTasks("2-3%1"), std::vector<int>({2, 3}));
  EXPECT_TRUE(expandArrayTasks("N/A").empty());
}

TEST(SlurmAccounting, ParsesSacct) {
  const std::string out =
      "812_0|COMPLETED|0:0|None|2026-12-13T10:00:00|2026-12-13T10:00:02|2026-12-13T10:01:00\n"
      "812_0.batch|COMPLETED|0:0||2026-12-13T10:00:02|2026-12-13T10:00:02|2026-12-13T10:01:00\n"
      "812_1|TIMEOUT|0:0|TimeLimit|2026-12-13T10:00:00|2026-12-13T10:00:02|2026-12-13T11:10:02\n"
      "812_2|OUT_OF_MEMORY|0:125|None|2026-12-13T10:00:00|2026-12-13T10:00:02|2026-12-13T10:03:00\n"
      "812_3|CANCELLED by 1000|0:0|None|2026-12-13T10:00:00|Unknown|2026-12-13T10:03:00\n"
      "812_[4-5]|PENDING|0:0|Resources|2026-12-13T10:00:00|Unknown|Unknown\n"
      "999_0|COMPLETED|0:0|None|x|y|z\n";
  const SlurmTasks t = parseSacct(out, "812");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t.at(0).state, "COMPLETED");
  EXPECT_EQ(t.at(1).state, "TIMEOUT");
  EXPECT_EQ(t.at(1).reason, "TimeLimit");
  EXPECT_EQ(t.at(2).state, "OUT_OF_MEMORY");
  EXPECT_EQ(t.at(3).state, "CANCELLED");
  EXPECT_EQ(t.at(5).state, "PENDING");
  EXPECT_TRUE(slurmStateActive(t.at(4).state));
  EXPECT_TRUE(slurmStateFinished(t.at(1).state));
  EXPECT_EQ(describeSlurmEnd(t.at(1)), "SLURM TIMEOUT: the task ran into its time limit (reason TimeLimit, from sacct)");
  EXPECT_EQ(describeSlurmEnd(t.at(2)), "SLURM OUT_OF_MEMORY: the task ran out of its memory allocation (exit code 0:125, from sacct)");
}

TEST(SlurmAccounting, ParsesScontrolAndSqueue) {
  const std::string sc =
      "JobId=13 ArrayJobId=12 ArrayTaskId=1 JobName=bench-m JobState=TIMEOUT Reason=TimeLimit Dependency=(null) ExitCode=0:15 "
      "SubmitTime=2026-12-13T12:55:49 StartTime=2026-12-13T12:55:57 EndTime=2026-12-13T12:57:15\n"
      "JobId=12 ArrayJobId=12 ArrayTaskId=2-4%2 JobName=bench-m JobState=PENDING Reason=JobArrayTaskLimit ExitCode=0:0\n"
      "JobId=14 ArrayJobId=12 ArrayTaskId=0 JobName=bench-m JobState=COMPLETED Reason=None ExitCode=0:0\n";
  const SlurmTasks t = parseScontrol(sc, "12");
  ASSERT_EQ(t.size(), 5u);
  EXPECT_EQ(t.at(1).state, "TIMEOUT");
  EXPECT_EQ(t.at(1).exit_code, "0:15");
  EXPECT_EQ(t.at(3).reason, "JobArrayTaskLimit");
  EXPECT_EQ(t.at(0).state, "COMPLETED");
  const SlurmTasks q = parseSqueue("3|RUNNING|None\n4|PENDING|Resources\n");
  ASSERT_EQ(q.size(), 2u);
  EXPECT_EQ(q.at(4).reason, "Resources");
}

// Stand-in SLURM tools in a folder put first on PATH.
void tool(const std::string& dir, const std::string& name, const std::string& body) {
  const std::string p = writeText(dir, name, "#!/bin/sh\n" + body);
  ::chmod(p.c_str(), 0755);
}

struct Fixture {
  std::string dir, data, bin, cfg;
};

Fixture fixture(const std::string& name) {
  Fixture f;
  f.dir = scratchDir(name);
  f.data = f.dir + "/data";
  SyntheticOptions o;
  o.frames = 8;
  o.width = 160;
  o.height = 120;
  generateSynthetic(f.data, o);
  f.bin = f.dir + "/bin";
  fs::create_directories(f.bin);
  f.cfg = writeText(f.dir, "c.yaml",
                    "name: s\noutput: " + f.dir + "/results\ndatasets:\n  - {name: tiny, type: tum, path: " + f.data +
                        "}\npipelines:\n  - {name: a, type: external, threads: 1, params: {command: 'cp " + f.data +
                        "/groundtruth.txt $BENCH_TRAJECTORY'}}\n  - {name: b, type: external, threads: 1, params: {command: 'sleep 1000'}}\n"
                        "executor:\n  slurm: {poll_seconds: 0.2}\n");
  return f;
}

int benchWithPath(const Fixture& f, const std::vector<std::string>& args, const std::string& path, std::string* output) {
  const CliRun r = bench(args, f.dir + "/log.txt", {"PATH=" + path});
  *output = r.output;
  return r.code;
}

TEST(SlurmExecutor, MergesTasksAndRecordsWhatSlurmKilled) {
  const Fixture f = fixture("slurm-fake");
  // sbatch runs array task 0 itself and "loses" task 1; sacct says task 1 hit its time limit.
  tool(f.bin, "sbatch", "script=$2\nSLURM_ARRAY_TASK_ID=0 SLURM_JOB_ID=4243 bash \"$script\" > /dev/null 2>&1\necho 4242\n");
  tool(f.bin, "squeue", "exit 0\n");
  tool(f.bin, "scontrol", "if [ \"$1\" = ping ]; then echo 'Slurmctld(primary) at fake is UP'; exit 0; fi\nexit 1\n");
  tool(f.bin, "sacct",
       "echo '4242_0|COMPLETED|0:0|None|2026-12-13T10:00:00|2026-12-13T10:00:01|2026-12-13T10:00:02'\n"
       "echo '4242_1|TIMEOUT|0:0|TimeLimit|2026-12-13T10:00:00|2026-12-13T10:00:01|2026-12-13T11:00:02'\n");
  std::string out;
  const int code = benchWithPath(f, {"run", f.cfg, "--executor", "slurm"}, f.bin + ":/usr/bin:/bin", &out);
  EXPECT_EQ(code, 1) << out;  // one run failed
  const std::string runs = f.dir + "/results/s/runs/tiny/";
  const auto a = nlohmann::json::parse(readFile(runs + "a/rep-0/metrics.json"));
  const auto b = nlohmann::json::parse(readFile(runs + "b/rep-0/metrics.json"));
  EXPECT_EQ(a["status"], "ok") << a.dump();
  EXPECT_TRUE(a.contains("eval"));
  EXPECT_EQ(b["status"], "failed");
  EXPECT_EQ(b["error"], "SLURM TIMEOUT: the task ran into its time limit (reason TimeLimit, from sacct)");
  EXPECT_EQ(b["slurm"]["job_id"], "4242");
  EXPECT_FALSE(fs::exists(runs + "b/rep-0.partial"));
  const std::string summary = readFile(f.dir + "/results/s/summary.md");
  EXPECT_NE(summary.find("tiny / b #0: SLURM TIMEOUT"), std::string::npos) << summary;
  const auto manifest = nlohmann::json::parse(readFile(f.dir + "/results/s/manifest.json"));
  EXPECT_EQ(manifest["executor"]["type"], "slurm");
  EXPECT_EQ(manifest["executor"]["job_id"], "4242");
  const auto report = nlohmann::json::parse(readFile(f.dir + "/results/s/slurm/submission-1/report.json"));
  EXPECT_EQ(report["ok"], 1);
  EXPECT_EQ(report["failed"], 1);
  EXPECT_GE(report["overhead"]["submit_to_start_mean_s"].get<double>(), 0.0);

  // --resume resubmits the failed run only; this time sbatch runs nothing and sacct has no record.
  tool(f.bin, "sbatch", "echo 4300\n");
  tool(f.bin, "sacct", "echo 'Slurm accounting storage is disabled' >&2; exit 1\n");
  ASSERT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm", "--resume", "--dry-run"}, f.bin + ":/usr/bin:/bin", &out), 0) << out;
  EXPECT_NE(out.find("--array=0-0\n"), std::string::npos) << out;
  EXPECT_NE(out.find("0: tiny / b #0"), std::string::npos) << out;
  EXPECT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm", "--resume"}, f.bin + ":/usr/bin:/bin", &out), 1) << out;
  const auto b2 = nlohmann::json::parse(readFile(runs + "b/rep-0/metrics.json"));
  EXPECT_NE(b2["error"].get<std::string>().find("without an accounting record"), std::string::npos) << b2.dump();
  EXPECT_EQ(nlohmann::json::parse(readFile(runs + "a/rep-0/metrics.json"))["status"], "ok");  // kept, not rerun
  // bench collect over both submissions writes the same tables again (removed first: they are its own).
  const std::string csv = readFile(f.dir + "/results/s/summary.csv");
  for (const char* t : {"summary.csv", "summary.md", "summary.json"}) fs::remove(f.dir + "/results/s/" + t);
  EXPECT_EQ(benchWithPath(f, {"collect", f.dir + "/results/s"}, f.bin + ":/usr/bin:/bin", &out), 1) << out;
  EXPECT_EQ(readFile(f.dir + "/results/s/summary.csv"), csv);
}

// The follower (bench run) is stopped while the job waits in the queue; the tasks run later;
// bench collect says "still active" (exit 3) until they have ended, then builds the tables from
// what the tasks wrote: the figures are the evaluator's on those trajectories.
TEST(SlurmExecutor, CollectAfterTheFollowerStopped) {
  const Fixture f = fixture("slurm-follower");
  const Trajectory gt = readTrajectory(f.data + "/groundtruth.txt");
  Trajectory est = gt;
  for (std::size_t i = 0; i < est.size(); ++i) est.poses[i](0, 3) += (i % 2 ? 0.01 : -0.01);  // 1 cm zig-zag
  writeTum(f.dir + "/zigzag.txt", est);
  const std::string cfg = writeText(f.dir, "follow.yaml",
                                    "name: s\noutput: " + f.dir + "/results\ndatasets:\n  - {name: tiny, type: tum, path: " + f.data +
                                        "}\npipelines:\n  - {name: a, type: external, threads: 1, params: {command: 'cp " + f.data +
                                        "/groundtruth.txt $BENCH_TRAJECTORY'}}\n  - {name: b, type: external, threads: 1, params: {command: 'cp " +
                                        f.dir + "/zigzag.txt $BENCH_TRAJECTORY'}}\nexecutor:\n  slurm: {poll_seconds: 0.2}\n");
  const std::string active = f.dir + "/queue-active";
  std::ofstream(active) << "1\n";
  tool(f.bin, "sbatch", "echo \"$2\" > " + f.dir + "/script-path\necho 5100\n");
  tool(f.bin, "squeue", "if [ -e " + active + " ]; then echo '0|PENDING|Priority'; echo '1|PENDING|Priority'; fi\nexit 0\n");
  tool(f.bin, "scontrol", "if [ \"$1\" = ping ]; then echo 'Slurmctld(primary) at fake is UP'; exit 0; fi\nexit 1\n");
  tool(f.bin, "sacct",
       "if [ -e " + active +
           " ]; then echo '5100_0|PENDING|0:0|Priority|2026-12-15T10:00:00|Unknown|Unknown'; "
           "echo '5100_1|PENDING|0:0|Priority|2026-12-15T10:00:00|Unknown|Unknown'; exit 0; fi\n"
           "echo '5100_0|COMPLETED|0:0|None|2026-12-15T10:00:00|2026-12-15T10:05:00|2026-12-15T10:05:01'\n"
           "echo '5100_1|COMPLETED|0:0|None|2026-12-15T10:00:00|2026-12-15T10:05:00|2026-12-15T10:05:02'\n");
  const std::string path = f.bin + ":/usr/bin:/bin";
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open((f.dir + "/follower.log").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    dup2(fd, 1);
    setenv("PATH", path.c_str(), 1);
    execl(BENCH_EXE, BENCH_EXE, "run", cfg.c_str(), "--executor", "slurm", static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto log = [&] { return fs::exists(f.dir + "/follower.log") ? readFile(f.dir + "/follower.log") : std::string(); };
  for (int i = 0; i < 300 && log().find("0 of 2 ended") == std::string::npos; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_NE(log().find("2 pending, 0 running, 0 of 2 ended"), std::string::npos) << log();
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(log().find("bench collect " + f.dir + "/results/s"), std::string::npos) << log();
  EXPECT_FALSE(fs::exists(f.dir + "/results/s/runs/tiny/a/rep-0/metrics.json"));
  std::string out;
  EXPECT_EQ(benchWithPath(f, {"collect", f.dir + "/results/s"}, path, &out), 3) << out;  // still queued
  EXPECT_NE(out.find("NOT COMPLETE"), std::string::npos) << out;
  // The cluster runs both tasks after the follower has gone.
  const std::string script = trim(readFile(f.dir + "/script-path"));
  for (const char* task : {"0", "1"}) {
    const CommandOutput t =
        execCapture({"env", "PATH=" + path, "SLURM_ARRAY_TASK_ID=" + std::string(task), "SLURM_JOB_ID=51" + std::string(task), "bash", script});
    ASSERT_EQ(t.exit_code, 0) << t.err;
  }
  fs::remove(active);
  ASSERT_EQ(benchWithPath(f, {"collect", f.dir + "/results/s"}, path, &out), 0) << out;
  const auto summary = nlohmann::json::parse(readFile(f.dir + "/results/s/summary.json"));
  ASSERT_EQ(summary["rows"].size(), 2u);
  const EvalResult want = evaluate(gt, readTrajectory(f.dir + "/zigzag.txt"), EvalOptions());
  for (const auto& row : summary["rows"]) {
    EXPECT_EQ(row["ok"], 1) << row.dump();
    const double ate = row["metrics"]["ate_rmse"]["mean"];
    if (row["pipeline"] == "a")
      EXPECT_LT(ate, 1e-9);
    else
      EXPECT_NEAR(ate, want.ape_translation.rmse, 1e-9);
  }
  EXPECT_GT(want.ape_translation.rmse, 0.005);
  EXPECT_NE(readFile(f.dir + "/results/s/summary.md").find("| tiny | b | 1/1 | 8/8 (1.000) |"), std::string::npos);
  const auto report = nlohmann::json::parse(readFile(f.dir + "/results/s/slurm/submission-1/report.json"));
  EXPECT_EQ(report["ok"], 2);
  EXPECT_EQ(report["failed"], 0);
}

TEST(SlurmExecutor, BadInputWritesNothing) {
  const Fixture f = fixture("slurm-bad");
  std::string out;
  // No sbatch on PATH (an empty folder is the whole PATH).
  EXPECT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm"}, f.bin, &out), 2);
  EXPECT_NE(out.find("the SLURM executor needs 'sbatch' on PATH"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(f.dir + "/results"));
  // A controller that does not answer.
  tool(f.bin, "sbatch", "echo 1\n");
  tool(f.bin, "squeue", "exit 0\n");
  tool(f.bin, "scontrol", "echo 'slurm_load_jobs error: Unable to contact slurm controller (connect failure)' >&2; exit 1\n");
  EXPECT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm"}, f.bin + ":/usr/bin:/bin", &out), 2);
  EXPECT_NE(out.find("the SLURM controller does not answer"), std::string::npos) << out;
  EXPECT_NE(out.find("Unable to contact slurm controller"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(f.dir + "/results"));
  // A rejected submission: the message from sbatch, no submission folder.
  tool(f.bin, "scontrol", "echo 'Slurmctld(primary) at fake is UP'\n");
  tool(f.bin, "sbatch", "echo 'sbatch: error: Batch job submission failed: Invalid account or account/partition combination' >&2; exit 1\n");
  EXPECT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm"}, f.bin + ":/usr/bin:/bin", &out), 2);
  EXPECT_NE(out.find("sbatch rejected the job (exit code 1): sbatch: error: Batch job submission failed: Invalid account"), std::string::npos) << out;
  EXPECT_TRUE(fs::is_empty(f.dir + "/results/s/slurm"));
  // The dry run writes nothing and needs no SLURM tools at all.
  fs::remove_all(f.dir + "/results");
  EXPECT_EQ(benchWithPath(f, {"run", f.cfg, "--executor", "slurm", "--dry-run"}, f.dir + "/nothing", &out), 0) << out;
  EXPECT_NE(out.find("#SBATCH --array=0-1\n"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(f.dir + "/results"));
}

}  // namespace
}  // namespace bench
