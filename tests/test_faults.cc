// Fault tests: each class of the integrity promises (docs/reliability.md) tried the way a user
// meets it — a changed config resumed, two runs on one folder, a pipeline that daemonises or
// floods its output, bench killed with -9, a full disk, outputs that would overwrite inputs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "datasets/images.h"
#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "src/core/evaluate.h"
#include "src/io/mesh_io.h"
#include "src/io/ply.h"
#include "src/io/trajectory_io.h"
#include "src/util/parallel.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// A small TUM-layout dataset, made once for the whole test program.
const std::string& tinyDataset() {
  static const std::string dir = generatedCorridorFolder("faults-data", 12, 160, 120);
  return dir;
}

std::string gtFile() { return tinyDataset() + "/groundtruth.txt"; }

std::string config(const std::string& out, const std::string& pipelines, const std::string& extra = "",
                   const std::string& dataset_path = tinyDataset()) {
  return tinyConfig(out, dataset_path, pipelines, extra);
}

std::string perfect(const std::string& name = "perfect", const std::string& params_extra = "") {
  return "  - name: " + name + "\n    type: external\n    params: {command: 'cp " + gtFile() + " $BENCH_TRAJECTORY" + params_extra + "'}\n";
}

bool alive(pid_t pid) {
  if (::kill(pid, 0) != 0) return false;
  // A zombie is dead for our purpose (waiting for its parent to reap it).
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string s;
  std::getline(in, s);
  const auto close = s.rfind(')');
  return close != std::string::npos && close + 2 < s.size() && s[close + 2] != 'Z';
}

pid_t readPid(const std::string& file) {
  for (int i = 0; i < 200 && (!fs::exists(file) || fs::file_size(file) == 0); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  long long p = 0;
  parseLong(trim(readFile(file)), p);
  return static_cast<pid_t>(p);
}

bool waitDead(pid_t pid, double seconds) {
  for (int i = 0; i < seconds * 20; ++i) {
    if (!alive(pid)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return !alive(pid);
}

pid_t spawnBench(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {BENCH_EXE};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> a;
  for (auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
  a.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    execv(BENCH_EXE, a.data());
    _exit(127);
  }
  return pid;
}

// --- 1. stale or foreign results ---------------------------------------------------------------

TEST(Faults, ResumeAfterAConfigChangeNeverAveragesStaleRuns) {
  const std::string d = scratchDir("faults-stale");
  // Two repeats of a pipeline whose error depends on its params (a constant offset).
  auto shifted = [&](const std::string& offset) {
    return "  - name: p\n    type: external\n    params: {command: \"awk '/^#/ {next} {$2 += " + offset + "; print}' " + gtFile() +
           " > $BENCH_TRAJECTORY\"}\n";
  };
  const std::string cfg = writeConfig(d, config(d + "/results", shifted("0"), "repeats: 2\n"));
  ASSERT_EQ(bench({"run", "--quiet", cfg}, d + "/1.log").code, 0) << readFile(d + "/1.log");
  const std::string runs = d + "/results/t/runs/tiny/p/";
  ASSERT_TRUE(fs::exists(runs + "rep-1"));
  // One repeat now, and the pipeline changed: --resume must rerun rep-0 and retire rep-1.
  writeConfig(d, config(d + "/results", shifted("0") + perfect("q"), "repeats: 1\n"));
  std::string text = readFile(cfg);
  text.replace(text.find("awk"), 3, "awk -v changed=1");
  writeConfig(d, text);
  const CliRun r = bench({"run", "--resume", cfg}, d + "/2.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tiny / p #0: made with other settings (changed: pipeline)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 run folder not in this config"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(runs + "rep-1"));
  std::size_t kept = 0;
  for (const auto& e : fs::recursive_directory_iterator(d + "/results/t/stale")) kept += e.path().filename() == "metrics.json";
  EXPECT_EQ(kept, 2u) << "both retired runs are kept under stale/, never deleted";
  const std::string md = readFile(d + "/results/t/summary.md");
  EXPECT_NE(md.find("| tiny | p | 1/1 |"), std::string::npos) << md;
  // The same config again: nothing changed, nothing reruns.
  const CliRun again = bench({"run", "--resume", cfg}, d + "/3.log");
  EXPECT_NE(again.output.find("2 runs, 0 ran, 2 skipped"), std::string::npos) << again.output;
  // The recorded identity names what produced the run.
  const auto m = metrics(runs + "rep-0");
  for (const char* k : {"dataset", "data", "pipeline", "evaluation", "seed", "revision", "hash"}) EXPECT_TRUE(m["identity"].contains(k)) << k;
}

// #45: a change of the evaluation options alone makes --resume evaluate the runs again (their
// identity's evaluation hash), and the new figures are the new options' (se3: no scale).
TEST(Faults, ResumeAfterAnEvaluationChangeRunsAgain) {
  const std::string d = scratchDir("faults-stale-eval");
  const std::string scaled = "  - name: p\n    type: external\n    params: {command: \"awk '/^#/ {next} {$2 *= 2; $3 *= 2; $4 *= 2; print}' " +
                             gtFile() + " > $BENCH_TRAJECTORY\"}\n";  // the truth at twice its size
  const std::string cfg = writeConfig(d, config(d + "/results", scaled));
  ASSERT_EQ(bench({"run", "--quiet", cfg}, d + "/1.log").code, 0) << readFile(d + "/1.log");
  const std::string run = d + "/results/t/runs/tiny/p/rep-0";
  EXPECT_LT(metrics(run)["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-4);  // sim3 takes the scale out (awk prints 6 digits)
  writeConfig(d, config(d + "/results", scaled, "evaluation: {alignment: se3}\n"));
  const CliRun r = bench({"run", "--resume", cfg}, d + "/2.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("tiny / p #0: made with other settings (changed: evaluation)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 ran"), std::string::npos) << r.output;
  const auto m = metrics(run);
  EXPECT_EQ(m["eval"]["alignment"]["type"], "se3");
  EXPECT_GT(m["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 0.01) << "a twice-too-large estimate without scale";
}

TEST(Faults, ReEvaluationNeverChangesTheRunAndUsesItsOwnGroundTruth) {
  const std::string d = scratchDir("faults-reeval");
  // A dataset of our own that we then change under the finished run.
  const std::string data = d + "/data";
  fs::copy(tinyDataset(), data, fs::copy_options::recursive);
  const std::string cfg = writeConfig(
      d, config(d + "/results", "  - name: p\n    type: external\n    params: {command: 'cp " + data + "/groundtruth.txt $BENCH_TRAJECTORY'}\n", "",
                data));
  ASSERT_EQ(bench({"run", "--quiet", cfg}, d + "/1.log").code, 0) << readFile(d + "/1.log");
  const std::string run = d + "/results/t/runs/tiny/p/rep-0";
  std::map<std::string, std::string> before;
  for (const auto& e : fs::directory_iterator(run)) before[e.path().filename().string()] = readFile(e.path().string());
  // The dataset's ground truth moves by 1 m in x: an old run must not change with it.
  std::string gt = readFile(data + "/groundtruth.txt"), moved;
  for (const std::string& line : [&] {
         std::vector<std::string> v;
         std::stringstream ss(gt);
         for (std::string l; std::getline(ss, l);) v.push_back(l);
         return v;
       }()) {
    auto f = splitFields(line);
    if (f.size() == 8 && line[0] != '#') f[1] = std::to_string(std::stod(f[1]) + 1.0);
    for (const auto& x : f) moved += x + " ";
    moved += "\n";
  }
  std::ofstream(data + "/groundtruth.txt") << moved;
  const CliRun r = bench({"eval", "--run", run, "--align", "none"}, d + "/2.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto j = nlohmann::json::parse(r.output.substr(r.output.find('{')));
  EXPECT_LT(j["ape"]["translation_m"]["rmse"].get<double>(), 1e-6) << "evaluated against the ground truth the run was made with";
  EXPECT_EQ(j["alignment"]["type"], "none");
  std::map<std::string, std::string> after;
  for (const auto& e : fs::directory_iterator(run)) after[e.path().filename().string()] = readFile(e.path().string());
  EXPECT_EQ(before, after) << "bench eval --run never modifies a finished run";
  const CliRun inside = bench({"eval", "--run", run, "--out", run + "/re.json"}, d + "/3.log");
  EXPECT_EQ(inside.code, 2);
  EXPECT_NE(inside.output.find("not written into the run folder"), std::string::npos) << inside.output;
  const CliRun out = bench({"eval", "--run", run, "--align", "se3", "--out", d + "/re.json"}, d + "/4.log");
  ASSERT_EQ(out.code, 0) << out.output;
  EXPECT_EQ(nlohmann::json::parse(readFile(d + "/re.json"))["alignment"]["type"], "se3");
}

// --- 2. concurrency and ownership --------------------------------------------------------------

TEST(Faults, ASecondBenchOnOneResultsFolderIsRefused) {
  const std::string d = scratchDir("faults-lock");
  const std::string cfg = writeConfig(
      d, config(d + "/results", "  - name: slow\n    type: external\n    params: {command: 'sleep 3; cp " + gtFile() + " $BENCH_TRAJECTORY'}\n"));
  const pid_t first = spawnBench({"run", "--quiet", cfg}, d + "/first.log");
  for (int i = 0; i < 100 && !fs::exists(d + "/results/t/manifest.json"); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const CliRun second = bench({"run", "--quiet", cfg}, d + "/second.log");
  EXPECT_EQ(second.code, 2);
  EXPECT_NE(second.output.find("is in use by another bench (pid " + std::to_string(first)), std::string::npos) << second.output;
  const CliRun summary = bench({"summary", d + "/results/t"}, d + "/summary.log");
  EXPECT_EQ(summary.code, 2) << summary.output;
  const CliRun waiting = bench({"run", "--quiet", "--wait", "--resume", cfg}, d + "/waiting.log");
  EXPECT_EQ(waiting.code, 0) << waiting.output;
  EXPECT_NE(waiting.output.find("waiting"), std::string::npos) << waiting.output;
  int status = 0;
  waitpid(first, &status, 0);
  EXPECT_EQ(WEXITSTATUS(status), 0) << readFile(d + "/first.log");
  EXPECT_EQ(metrics(d + "/results/t/runs/tiny/slow/rep-0")["status"], "ok");
}

TEST(Faults, GeneratedDataNeverOverwritesAUsersFolder) {
  const std::string d = scratchDir("faults-synth");
  fs::create_directories(d + "/mine");
  std::ofstream(d + "/mine/notes.txt") << "my data";
  const std::string cfg = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: c\n    type: synthetic\n    path: " + d +
                          "/mine\n    synthetic: {frames: 4, width: 64, height: 48}\npipelines:\n" + perfect();
  const CliRun r = bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/1.log");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("not empty and not a synthetic dataset"), std::string::npos) << r.output;
  EXPECT_EQ(readFile(d + "/mine/notes.txt"), "my data");
  EXPECT_EQ(std::distance(fs::directory_iterator(d + "/mine"), fs::directory_iterator()), 1);
  const CliRun s = bench({"synth", d + "/mine", "--frames", "4"}, d + "/2.log");
  EXPECT_EQ(s.code, 2);
  EXPECT_EQ(readFile(d + "/mine/notes.txt"), "my data");
  // A generated folder with other options is not regenerated for another config either.
  ASSERT_EQ(bench({"synth", d + "/gen", "--frames", "4", "--width", "64", "--height", "48"}, d + "/3.log").code, 0);
  std::string other = cfg;
  other.replace(other.find(d + "/mine"), (d + "/mine").size(), d + "/gen");
  other.replace(other.find("frames: 4"), 9, "frames: 5");
  const CliRun o = bench({"run", "--quiet", writeConfig(d, other)}, d + "/4.log");
  EXPECT_EQ(o.code, 2);
  EXPECT_NE(o.output.find("holds a synthetic dataset made with other options"), std::string::npos) << o.output;
}

TEST(Faults, OutputsNeverOverwriteTheirInputs) {
  const std::string d = scratchDir("faults-overwrite");
  const std::string mesh = tinyDataset() + "/mesh.ply";
  fs::copy_file(mesh, d + "/m.ply");
  const std::string before = readFile(d + "/m.ply");
  const CliRun t = bench({"model", "tin2poly", d + "/m.ply", d + "/m.ply"}, d + "/1.log");
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.output.find("refusing to overwrite"), std::string::npos) << t.output;
  fs::create_symlink(d + "/m.ply", d + "/link.ply");
  EXPECT_EQ(bench({"model", "tin2poly", d + "/m.ply", d + "/link.ply"}, d + "/2.log").code, 2);
  EXPECT_EQ(bench({"c2m", "--cloud", d + "/m.ply", "--mesh", mesh, "--out", d + "/m.ply"}, d + "/3.log").code, 2);
  EXPECT_EQ(readFile(d + "/m.ply"), before);
  for (const char* angle : {"0", "91", "nan", "-5"}) {
    const CliRun a = bench({"model", "tin2poly", d + "/m.ply", d + "/out.cao", "--angle", angle}, d + "/4.log");
    EXPECT_EQ(a.code, 2) << angle;
    EXPECT_NE(a.output.find("--angle"), std::string::npos) << angle << ": " << a.output;
  }
}

// --- 3. processes ----------------------------------------------------------------------------

TEST(Faults, ADaemonisedChildDiesWithItsRun) {
  const std::string d = scratchDir("faults-daemon");
  const std::string pipes = "  - name: daemon\n    type: external\n    params: {command: 'setsid sleep 300 & echo $! > " + d + "/ok.pid; cp " +
                            gtFile() +
                            " $BENCH_TRAJECTORY'}\n"
                            "  - name: hang\n    type: external\n    timeout: 2\n    params: {command: 'setsid sh -c \"sleep 300\" & echo $! > " +
                            d + "/hang.pid; sleep 300'}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  EXPECT_EQ(r.code, 1) << r.output;
  const pid_t ok = readPid(d + "/ok.pid"), hang = readPid(d + "/hang.pid");
  ASSERT_GT(ok, 0);
  ASSERT_GT(hang, 0);
  EXPECT_TRUE(waitDead(ok, 2)) << "a daemon of a run that ended normally survived";
  EXPECT_TRUE(waitDead(hang, 2)) << "a daemon of a run that timed out survived";
  EXPECT_EQ(metrics(d + "/results/t/runs/tiny/daemon/rep-0")["status"], "ok");
}

TEST(Faults, KillDashNineOfBenchEndsTheRunsAndResumeStartsClean) {
  const std::string d = scratchDir("faults-kill9");
  const std::string flag = d + "/second-time";
  const std::string pipes = "  - name: p\n    type: external\n    params: {command: 'if [ -f " + flag + " ]; then cp " + gtFile() +
                            " $BENCH_TRAJECTORY; else setsid sleep 300 & echo $! > " + d + "/daemon.pid; echo $$ > " + d +
                            "/shell.pid; sleep 300; fi'}\n";
  const std::string cfg = writeConfig(d, config(d + "/results", pipes));
  const pid_t b = spawnBench({"run", "--quiet", cfg}, d + "/first.log");
  const pid_t daemon = readPid(d + "/daemon.pid"), shell = readPid(d + "/shell.pid");
  ASSERT_GT(daemon, 0);
  ASSERT_GT(shell, 0);
  kill(b, SIGKILL);
  waitpid(b, nullptr, 0);
  EXPECT_TRUE(waitDead(shell, 5)) << "the run's process survived bench";
  EXPECT_TRUE(waitDead(daemon, 5)) << "a daemon of the run survived bench";
  std::ofstream(flag) << "";
  const CliRun r = bench({"run", "--resume", cfg}, d + "/second.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(metrics(d + "/results/t/runs/tiny/p/rep-0")["status"], "ok");
  for (const auto& e : fs::directory_iterator(d + "/results/t/runs/tiny/p"))
    EXPECT_EQ(e.path().filename().string().find(".partial"), std::string::npos) << "left behind: " << e.path();
}

TEST(Faults, AFloodOfOutputWithoutNewlinesIsStillStoppedAndBounded) {
  const std::string d = scratchDir("faults-flood");
  const std::string pipes =
      "  - name: flood\n    type: external\n    timeout: 3\n    params: {command: 'cat /dev/zero'}\n"
      "  - name: lines\n    type: external\n    params: {command: 'yes | head -c 30000000; cp " +
      gtFile() + " $BENCH_TRAJECTORY'}\n";
  const auto t0 = std::chrono::steady_clock::now();
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 40.0);
  EXPECT_EQ(r.code, 1) << r.output.substr(0, 2000);
  const std::string flood = d + "/results/t/runs/tiny/flood/rep-0";
  const auto m = metrics(flood);
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["error"].get<std::string>().find("timed out"), std::string::npos);
  EXPECT_LT(fs::file_size(flood + "/metrics.json"), 100000u);
  EXPECT_LT(fs::file_size(flood + "/log.txt"), 12u << 20);
  EXPECT_NE(readFile(flood + "/log.txt").find("bytes of output left out here"), std::string::npos);
  const std::string lines = d + "/results/t/runs/tiny/lines/rep-0";
  EXPECT_EQ(metrics(lines)["status"], "ok");
  EXPECT_LT(fs::file_size(lines + "/log.txt"), 12u << 20);
}

// --- 5. counts tell the truth ----------------------------------------------------------------

TEST(Faults, ACorruptOrMissingMetricsFileIsAFailedRun) {
  const std::string d = scratchDir("faults-corrupt");
  const std::string cfg = writeConfig(d, config(d + "/results", perfect(), "repeats: 3\n"));
  ASSERT_EQ(bench({"run", "--quiet", cfg}, d + "/1.log").code, 0);
  const std::string runs = d + "/results/t/runs/tiny/perfect/";
  std::ofstream(runs + "rep-1/metrics.json") << "{ not json";
  fs::remove_all(runs + "rep-2");
  const CliRun s = bench({"summary", d + "/results/t"}, d + "/2.log");
  ASSERT_EQ(s.code, 0) << s.output;
  EXPECT_NE(s.output.find("| tiny | perfect | 1/3 |"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("#1: metrics.json unreadable"), std::string::npos) << s.output;
  EXPECT_NE(s.output.find("#2: missing: the run has not run"), std::string::npos) << s.output;
}

TEST(Faults, SparseGroundTruthDoesNotLowerTheRegisteredFraction) {
  const std::string d = scratchDir("faults-sparse");
  const std::string data = d + "/data";
  fs::copy(tinyDataset(), data, fs::copy_options::recursive);
  // Ground truth for the first half of the frames only; the estimate has every frame.
  std::string gt = readFile(data + "/groundtruth.txt"), half;
  int kept = 0;
  std::stringstream ss(gt);
  for (std::string l; std::getline(ss, l);)
    if (l[0] == '#' || kept++ < 6) half += l + "\n";
  std::ofstream(data + "/groundtruth.txt") << half;
  const std::string cfg = writeConfig(d, config(d + "/results", perfect(), "", data));
  const CliRun r = bench({"run", "--quiet", cfg}, d + "/1.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/perfect/rep-0");
  EXPECT_EQ(m["eval"]["registered"]["expected_frames"], 6);
  EXPECT_DOUBLE_EQ(m["eval"]["registered"]["fraction"].get<double>(), 1.0);
}

TEST(Faults, AFailedC2MMakesTheCellFailedWithItsReason) {
  const std::string d = scratchDir("faults-c2m");
  // The pipeline writes a cloud that is not a PLY file; the dataset has a reference mesh.
  const std::string pipes =
      "  - name: p\n    type: external\n    params: {command: 'cp " + gtFile() + " $BENCH_TRAJECTORY; echo garbage > $BENCH_CLOUD'}\n";
  std::string text = config(d + "/results", pipes);
  text.replace(text.find("\npipelines:"), 0, "\n    reference_mesh: " + tinyDataset() + "/mesh.ply");
  const CliRun r = bench({"run", "--quiet", writeConfig(d, text)}, d + "/1.log");
  EXPECT_EQ(r.code, 1) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/p/rep-0");
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["error"].get<std::string>().find("C2M: "), std::string::npos) << m.dump(2);
  EXPECT_NE(readFile(d + "/results/t/summary.md").find("| tiny | p | 0/1 | FAILED"), std::string::npos);
}

// --- 4. inputs that parse but mean nothing ----------------------------------------------------

TEST(Faults, MeaninglessPosesAreErrorsNamingFileAndLine) {
  const std::string d = scratchDir("faults-poses");
  const std::string zero = writeText(d, "zero.txt", "1 0 0 0 0 0 0 1\n2 1 0 0 0 0 0 0\n3 2 0 0 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readTum(zero); }).find("zero.txt:2: quaternion (0 0 0 0) has norm 0"), std::string::npos)
      << errorOf([&] { readTum(zero); });
  const std::string tiny = writeText(d, "tiny.csv", "1,0,0,0,1e-9,0,0,0\n");
  EXPECT_NE(errorOf([&] { readEuroc(tiny); }).find("tiny.csv:1: quaternion"), std::string::npos);
  const std::string kitti = writeText(d, "k.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n0 0 0 1 0 0 0 2 0 0 0 3\n");
  EXPECT_NE(errorOf([&] { readKitti(kitti, ""); }).find("k.txt:2: the 3x3 block is not a rotation"), std::string::npos)
      << errorOf([&] { readKitti(kitti, ""); });
  const std::string images = writeText(d, "images.txt", "1 0 0 0 0 0 0 0 1 a.png\n\n");
  EXPECT_NE(errorOf([&] { readColmapImages(images); }).find("images.txt:1: quaternion"), std::string::npos);
}

TEST(Faults, EvaluationRefusesUndefinedAlignmentsAndNonFiniteFigures) {
  Trajectory flat, moving, huge;
  for (int i = 0; i < 10; ++i) {
    flat.push(i, makePose(Mat3::Identity(), Vec3(1, 2, 3)));
    moving.push(i, makePose(Mat3::Identity(), Vec3(i, 0.1 * i * i, 0)));
    huge.push(i, makePose(Mat3::Identity(), Vec3(1e300 * (i + 1), 0, 0)));
  }
  EvalOptions o;
  auto message = [&](const Trajectory& gt, const Trajectory& est) {
    try {
      evaluate(gt, est, o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(flat, moving).find("ground-truth positions are all in one place"), std::string::npos);  // was ATE 0
  o.alignment = Alignment::Se3;
  EXPECT_NE(message(flat, moving).find("ground-truth positions are all in one place"), std::string::npos);
  o.alignment = Alignment::None;
  EXPECT_NE(message(moving, huge).find("not finite"), std::string::npos) << message(moving, huge);
}

TEST(Faults, DepthOfAnotherSizeIsAnErrorNamingTheFile) {
  const std::string d = scratchDir("faults-depth");
  fs::copy(tinyDataset(), d + "/data", fs::copy_options::recursive);
  // One depth map of the wrong size among the right ones.
  std::string first;
  for (const auto& e : fs::directory_iterator(d + "/data/depth"))
    if (first.empty() || e.path().string() < first) first = e.path().string();
  cv::imwrite(first, cv::Mat(60, 80, CV_16U, cv::Scalar(5000)));
  const Dataset data = loadFolder("tum", d + "/data", "x");
  const std::string e = errorOf([&] { loadDepth(data, 0); });
  EXPECT_NE(e.find(first + ": depth image is 80x60 but the colour image is 160x120"), std::string::npos) << e;
  EXPECT_EQ(loadDepth(data, 1).cols, 160);
}

TEST(Faults, NumberedFramesAreInTheOrderOfTheirNumbers) {
  const std::string d = scratchDir("faults-7scenes");
  // Unpadded numbers: as text, frame-10 would come before frame-2.
  for (int i : {1, 2, 10}) {
    const std::string stem = d + "/frame-" + std::to_string(i);
    cv::imwrite(stem + ".color.png", cv::Mat(48, 64, CV_8UC3, cv::Scalar(i, i, i)));
    std::ofstream(stem + ".pose.txt") << "1 0 0 " << i << "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n";
  }
  const Dataset data = loadFolder("7scenes", d, "x");
  ASSERT_EQ(data.frames.size(), 3u);
  EXPECT_EQ(data.frames[0].id, 1u);
  EXPECT_EQ(data.frames[1].id, 2u);
  EXPECT_EQ(data.frames[2].id, 10u);
  EXPECT_DOUBLE_EQ((*data.frames[2].gt)(0, 3), 10.0);
  std::ofstream(d + "/frame-2.pose.txt") << "0 0 0 0\n0 0 0 0\n0 0 0 0\n0 0 0 1\n";
  EXPECT_TRUE(throwsWith([&] { loadFolder("7scenes", d, "x"); }, "frame-2.pose.txt: pose: the 3x3 block is not a rotation"));
}

TEST(Faults, PlyThatParsesButMeansNothingIsAnError) {
  const std::string d = scratchDir("faults-ply");
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string floats = writeText(d, "f.ply",
                                       head +
                                           "element face 1\nproperty list uchar float vertex_indices\nend_header\n"
                                           "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
  EXPECT_NE(errorOf([&] { readPlyMesh(floats); }).find("vertex indices are integers"), std::string::npos) << errorOf([&] { readPlyMesh(floats); });
  const std::string listx = writeText(d, "l.ply",
                                      "ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\nproperty float y\n"
                                      "property float z\nend_header\n2 1 2 3 4\n");
  EXPECT_NE(errorOf([&] { readPlyCloud(listx); }).find("vertex property 'x' is a list"), std::string::npos) << errorOf([&] { readPlyCloud(listx); });
  EXPECT_NE(errorOf([&] { readPlyMesh(listx); }).find("vertex property 'x' is a list"), std::string::npos);
  // A vertex that is not a point (binary: no text parser stands in the way of an infinity).
  std::string bin =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float corners[9] = {0, 0, 0, 1, 0, 0, std::numeric_limits<float>::infinity(), 1, 0};
  bin.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const unsigned char three = 3;
  const int face[3] = {0, 1, 2};
  bin.append(reinterpret_cast<const char*>(&three), 1).append(reinterpret_cast<const char*>(face), sizeof face);
  const std::string inf = writeText(d, "i.ply", bin);
  EXPECT_NE(errorOf([&] { readPlyMesh(inf); }).find("i.ply: mesh vertex 2 is not finite"), std::string::npos) << errorOf([&] { readPlyMesh(inf); });
  // A count far beyond what the file holds is refused before anything is allocated for it.
  const std::string huge = writeText(d, "h.ply",
                                     "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000000\nproperty float x\n"
                                     "property float y\nproperty float z\nend_header\nabc");
  EXPECT_NE(errorOf([&] { readPlyCloud(huge); }).find("more than the file's 3 bytes of data can hold"), std::string::npos)
      << errorOf([&] { readPlyCloud(huge); });
  const std::string degenerate = writeText(d, "d.ply",
                                           head +
                                               "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                               "0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n");
  const CliRun t = bench({"model", "tin2poly", degenerate, d + "/d.cao"}, d + "/t.log");
  EXPECT_EQ(t.code, 2);
  EXPECT_NE(t.output.find("no proper triangle"), std::string::npos) << t.output;
  EXPECT_FALSE(fs::exists(d + "/d.cao"));
}

// --- 6. a thread pool that cannot start a thread ------------------------------------------------

TEST(Faults, PoolsThatCannotStartAThreadStillFinishTheWork) {
  // A pids cgroup that admits no new task: in it, std::thread cannot start.
  const std::string cg = "/sys/fs/cgroup/pids/bench-test-" + std::to_string(::getpid());
  if (::mkdir(cg.c_str(), 0755) != 0) GTEST_SKIP() << "cannot make a pids cgroup here (needs root and cgroup v1 pids): " << std::strerror(errno);
  struct Remove {
    std::string p;
    ~Remove() { ::rmdir(p.c_str()); }
  } remove{cg};
  const pid_t child = fork();
  if (child == 0) {
    std::ofstream(cg + "/pids.max") << "1";
    std::ofstream(cg + "/cgroup.procs") << ::getpid();
    bool refused = false;
    try {
      std::thread t([] {});
      t.join();
    } catch (const std::system_error&) {
      refused = true;
    }
    if (!refused) _exit(3);  // the limit did not hold: nothing tested
    std::vector<int> v(1000, 0);
    parallelFor(v.size(), 4, [&](std::size_t b, std::size_t e) {
      for (std::size_t i = b; i < e; ++i) v[i] = static_cast<int>(i);
    });
    std::atomic<int> next{0}, sum{0};
    runWorkers(4, [&] {
      for (int i = next++; i < 100; i = next++) sum += i;
    });
    long total = 0;
    for (int x : v) total += x;
    _exit(total == 999L * 1000 / 2 && sum == 4950 ? 0 : 4);
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "the pool aborted (std::terminate) instead of finishing the work";
  if (WEXITSTATUS(status) == 3) GTEST_SKIP() << "the pids limit does not stop threads here";
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// --- 7. bounded work on hostile files -----------------------------------------------------------

TEST(Faults, HostileFilesAreRefusedWithBoundedWorkAndMessages) {
  const std::string d = scratchDir("faults-hostile");
  // A CAO include graph that loads each file twice, 16 deep: 65536 loads unless bounded in total.
  const std::string body = "0\n0\n0\n0\n";
  for (int i = 0; i < 16; ++i)
    writeText(d, "m" + std::to_string(i) + ".cao",
              "V1\nload(\"m" + std::to_string(i + 1) + ".cao\")\nload(\"m" + std::to_string(i + 1) + ".cao\")\n" + body);
  writeText(d, "m16.cao", "V1\n" + body);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(errorOf([&] { readMesh(d + "/m0.cao"); }).find("load()s more than 256 files"), std::string::npos)
      << errorOf([&] { readMesh(d + "/m0.cao"); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  // Binary garbage and a 100 kB token are not echoed back whole.
  std::string junk = "1 2 3 ";
  junk += std::string(100000, 'x');
  junk += std::string("\x01\x02\xff\xfe", 4) + " 5 6 7 8\n";
  const std::string f = writeText(d, "junk.txt", junk);
  const std::string e = errorOf([&] { readTum(f); });
  EXPECT_LT(e.size(), 600u) << e.size();
  EXPECT_EQ(e.find('\x01'), std::string::npos);
  EXPECT_NE(e.find("more bytes"), std::string::npos) << e;
}

// --- diverged results (issue 15): numbers kept, marked ---------------------------------------

TEST(Faults, ABrokenButConsistentResultIsMarkedDiverged) {
  Trajectory gt, est;
  for (int i = 0; i < 20; ++i) {
    gt.push(i, makePose(Mat3::Identity(), Vec3(0.25 * i, 0.02 * i * i, 0)));
    est.push(i, makePose(Mat3::Identity(), Vec3(0.25 * i + (i % 2 ? 1.5 : -1.5), 0.02 * i * i, 0)));
  }
  EvalOptions o;
  const EvalResult clean = evaluate(gt, gt, o);
  EXPECT_TRUE(clean.diverged_reason.empty()) << clean.diverged_reason;
  const EvalResult broken = evaluate(gt, est, o);
  EXPECT_NE(broken.diverged_reason.find("more than 10 % of the trajectory's extent"), std::string::npos) << broken.diverged_reason;
  // Orientation wrong everywhere, positions right (an estimate that flipped its camera): the
  // quick start's COLMAP corridor cell looked so (ATE 1.0 m on 5.4 m, rotation 61 deg).
  const std::string d = scratchDir("faults-diverged");
  const std::string pipes = "  - name: flipped\n    type: external\n    params: {command: \"awk '/^#/ {next} {print $1, $2, $3, $4, 1, 0, 0, 0}' " +
                            gtFile() + " > $BENCH_TRAJECTORY\"}\n" + perfect();
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/flipped/rep-0");
  EXPECT_EQ(m["status"], "ok");
  EXPECT_NE(m.value("diverged", "").find("orientation error"), std::string::npos) << m.dump(2);
  EXPECT_FALSE(metrics(d + "/results/t/runs/tiny/perfect/rep-0").contains("diverged"));
  const std::string md = readFile(d + "/results/t/summary.md");
  EXPECT_NE(md.find("| tiny | flipped | 1/1 | 12/12 (1.000) (DIVERGED)"), std::string::npos) << md;
  EXPECT_NE(md.find("## Diverged runs"), std::string::npos) << md;
  EXPECT_NE(readFile(d + "/results/t/tables.md").find("(DIVERGED)"), std::string::npos);
  EXPECT_EQ(md.find("| tiny | perfect | 1/1 | 1.000 (DIVERGED)"), std::string::npos) << md;
}

// --- 8. disk full ------------------------------------------------------------------------------

TEST(Faults, AFullDiskStopsTheMatrixAndStillWritesTheTables) {
  const std::string d = scratchDir("faults-enospc");
  const std::string mnt = d + "/small";
  fs::create_directories(mnt);
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=4m") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs here (needs root): " << std::strerror(errno);
  struct Unmount {
    std::string p;
    ~Unmount() { ::umount2(p.c_str(), MNT_DETACH); }
  } unmount{mnt};
  // The first run fills the disk from inside its own folder, so the harness's own files do not
  // fit; the second run must not start.
  const std::string pipes = "  - name: filler\n    type: external\n    params: {command: 'cp " + gtFile() +
                            " $BENCH_TRAJECTORY; cat /dev/zero > $BENCH_OUT/fill 2>/dev/null; true'}\n" + perfect("after");
  const CliRun r = bench({"run", writeConfig(d, config(mnt + "/results", pipes))}, d + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("No space left on device"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no more runs are started"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("after #0: running"), std::string::npos) << r.output;
  const auto m = metrics(mnt + "/results/t/runs/tiny/filler/rep-0");
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["error"].get<std::string>().find("No space left on device"), std::string::npos) << m.dump(2);
  const std::string md = readFile(mnt + "/results/t/summary.md");
  EXPECT_NE(md.find("| tiny | filler | 0/1 | FAILED"), std::string::npos) << md;
  EXPECT_NE(md.find("| tiny | after | 0/1 | FAILED"), std::string::npos) << md;
  EXPECT_NE(md.find("after #0: missing"), std::string::npos) << md;
}

}  // namespace
}  // namespace bench
