// bench run end to end: isolated runs, failures recorded, the matrix goes on, resume after an
// interrupt, COLMAP on a tiny synthetic dataset.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "datasets/loaders/registry.h"
#include "datasets/synthetic/generator.h"
#include "src/core/evaluate.h"
#include "src/io/colmap_model.h"
#include "src/io/trajectory_io.h"
#include "src/io/ply.h"
#include "src/report/summary.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_geodesy.h"
#include "tests/test_layouts.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// A small synthetic dataset, made once for the whole test program.
const std::string& tinyDataset() {
  static const std::string dir = generatedCorridorFolder("runner-data", 20, 320, 240);
  return dir;
}

std::string config(const std::string& out, const std::string& pipelines, const std::string& extra = "") {
  return tinyConfig(out, tinyDataset(), pipelines, extra);
}

TEST(Runner, CrashAndHangAreFailedRunsAndTheMatrixGoesOn) {
  const std::string d = scratchDir("runner-fail");
  const std::string gt = tinyDataset() + "/groundtruth.txt";
  const std::string pipes =
      "  - name: crash\n    type: external\n    params: {command: 'kill -SEGV $$'}\n"
      "  - name: hang\n    type: external\n    timeout: 2\n    params: {command: 'sleep 60'}\n"
      "  - name: garbage\n    type: external\n    params: {command: 'echo not a pose > $BENCH_TRAJECTORY'}\n"
      "  - name: perfect\n    type: external\n    params: {command: 'cp " +
      gt + " $BENCH_TRAJECTORY'}\n";
  const auto t0 = std::chrono::steady_clock::now();
  const CliRun r = bench({"run", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0) << "the hang must be cut by its timeout";
  EXPECT_EQ(r.code, 1) << r.output;  // some runs failed
  const std::string runs = d + "/results/t/runs/tiny/";
  const auto crash = metrics(runs + "crash/rep-0");
  EXPECT_EQ(crash["status"], "failed");
  EXPECT_NE(crash["error"].get<std::string>().find("signal 11"), std::string::npos) << crash.dump();
  const auto hang = metrics(runs + "hang/rep-0");
  EXPECT_EQ(hang["status"], "failed");
  EXPECT_NE(hang["error"].get<std::string>().find("timed out"), std::string::npos) << hang.dump();
  const auto garbage = metrics(runs + "garbage/rep-0");
  EXPECT_EQ(garbage["status"], "failed");
  EXPECT_NE(garbage["error"].get<std::string>().find("trajectory.txt:1:"), std::string::npos) << garbage.dump();
  const auto perfect = metrics(runs + "perfect/rep-0");
  ASSERT_EQ(perfect["status"], "ok") << perfect.dump();
  EXPECT_LT(perfect["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-6);
  EXPECT_EQ(perfect["eval"]["registered"]["fraction"], 1.0);
  EXPECT_GT(perfect["timing"]["wall_s"].get<double>(), 0.0);
  for (const char* f : {"trajectory.txt", "log.txt", "config.yaml", "versions.json", "timing.json", "spec.json"})
    EXPECT_TRUE(fs::exists(runs + "perfect/rep-0/" + f)) << f;
  const std::string md = readFile(d + "/results/t/summary.md");
  EXPECT_NE(md.find("| tiny | crash | 0/1 | FAILED"), std::string::npos) << md;
  EXPECT_NE(md.find("| tiny | perfect | 1/1 | 20/20 (1.000) | 0.0000"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(d + "/results/t/tables.md"));
  EXPECT_TRUE(fs::exists(d + "/results/t/summary.csv"));
  const auto manifest = nlohmann::json::parse(readFile(d + "/results/t/manifest.json"));
  EXPECT_EQ(manifest["seeds"].size(), 4u);
  EXPECT_FALSE(manifest["versions"]["git_revision"].get<std::string>().empty());
}

TEST(Runner, InterruptKeepsFinishedRunsAndResumeSkipsThem) {
  const std::string d = scratchDir("runner-resume");
  const std::string gt = tinyDataset() + "/groundtruth.txt";
  std::string pipes;
  for (int i = 0; i < 4; ++i)
    pipes += "  - name: slow" + std::to_string(i) + "\n    type: external\n    params: {command: 'sleep 1.5; cp " + gt + " $BENCH_TRAJECTORY'}\n";
  const std::string cfg = writeConfig(d, config(d + "/results", pipes));
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = ::open((d + "/first.log").c_str(), O_WRONLY | O_CREAT, 0644);
    dup2(fd, 2);
    execl(BENCH_EXE, BENCH_EXE, "run", cfg.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const std::string first = d + "/results/t/runs/tiny/slow0/rep-0/metrics.json";
  for (int i = 0; i < 200 && !fs::exists(first); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(first));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // inside the second run
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_EQ(metrics(d + "/results/t/runs/tiny/slow0/rep-0")["status"], "ok");
  EXPECT_FALSE(fs::exists(d + "/results/t/runs/tiny/slow1/rep-0.partial"));
  EXPECT_FALSE(fs::exists(d + "/results/t/runs/tiny/slow3/rep-0"));
  EXPECT_TRUE(fs::exists(d + "/results/t/summary.md"));
  const CliRun again = bench({"run", "--resume", cfg}, d + "/second.log");
  EXPECT_EQ(again.code, 0) << again.output;
  EXPECT_NE(again.output.find("slow0 #0: done before, skipped"), std::string::npos) << again.output;
  EXPECT_NE(again.output.find("4 runs, 3 ran, 1 skipped, 0 failed"), std::string::npos) << again.output;
  for (int i = 0; i < 4; ++i) EXPECT_EQ(metrics(d + "/results/t/runs/tiny/slow" + std::to_string(i) + "/rep-0")["status"], "ok");
}

// COLMAP through the harness on Castle-simu (Debian's visp-images-data): the converted poses are
// exactly COLMAP's own model (world-to-camera qvec/tvec inverted, image names back to frames),
// and every run is either sound against the ground truth or flagged DIVERGED, never a broken
// result shown clean. COLMAP 3.8 is not deterministic here: measured 2026-12-15, 4 of 12 runs on
// Castle-simu start from an initial pair whose planar two-view ambiguity turns every camera by
// ~90 deg (ATE 33-37 mm; the same database gives either outcome with another init_min_tri_angle).
// Sound runs: ATE 1.4-25.6 mm (25.6 once in CI, 2026-12-18: COLMAP's threads make its runs differ),
// rotation 0.39-1.8 deg; the bounds below sit between the two.
TEST(Runner, ColmapPosesAreItsModelAndSoundOrFlagged) {
  if (!programAvailable("colmap")) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  const std::string castle = "/usr/share/visp-images-data/ViSP-images/mbt-depth/Castle-simu";
  if (!fs::exists(castle + "/Images")) GTEST_SKIP() << "visp-images-data is not installed (scripts/install-deps.sh installs it)";
  const std::string d = scratchDir("runner-colmap");
  const std::string cfg = "name: t\noutput: " + d + "/results\nrepeats: 2\ndatasets:\n  - {name: castle, type: castle, path: " + castle +
                          "}\npipelines:\n  - name: colmap\n    type: colmap\n    threads: 2\n"
                          "    params: {matching: sequential, overlap: 8, max_features: 2048}\n";
  // Nothing outside the results: COLMAP's glog writes its own log files into $TMPDIR unless told not to.
  const std::string tmp = d + "/tmp";
  fs::create_directories(tmp);
  const CliRun r = bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/log.txt", {"TMPDIR=" + tmp});
  ASSERT_EQ(r.code, 0) << r.output;
  for (const auto& e : fs::directory_iterator(tmp)) ADD_FAILURE() << "written outside the results: " << e.path();
  EXPECT_NE(readFile(d + "/results/t/runs/castle/colmap/rep-0/work/colmap/colmap.log").find("Elapsed time"), std::string::npos)
      << "COLMAP's log is in the work folder";
  const Dataset data = loadFolder("castle", castle, "castle");
  int sound = 0;
  for (int rep = 0; rep < 2; ++rep) {
    const std::string run = d + "/results/t/runs/castle/colmap/rep-" + std::to_string(rep);
    const auto m = metrics(run);
    ASSERT_EQ(m["status"], "ok") << m.dump(2);
    EXPECT_EQ(m["eval"]["registered"]["fraction"].get<double>(), 1.0);
    for (const char* st : {"extraction", "matching", "mapping"}) EXPECT_TRUE(m["timing"]["stages_s"].contains(st)) << st;
    EXPECT_TRUE(fs::exists(run + "/cloud.ply"));
    EXPECT_EQ(nlohmann::json::parse(readFile(run + "/versions.json"))["colmap"], "3.8");
    // The trajectory is COLMAP's model: x_cam = R(q) X + t, so the camera-to-world pose is (R^T, -R^T t).
    const Trajectory traj = readTrajectory(run + "/trajectory.txt");
    ASSERT_EQ(traj.size(), data.frames.size());
    std::size_t checked = 0;
    // The pipeline keeps COLMAP's largest model; COLMAP numbers its models 0, 1, ... and a small
    // model 0 beside the full one happens (seen in CI: 3 images in model 0, 40 in model 1).
    std::string largest;
    std::size_t most = 0;
    for (const auto& e : fs::directory_iterator(run + "/work/colmap"))
      if (e.is_directory() && e.path().filename().string().rfind("model_txt_", 0) == 0) {
        const std::size_t n = readColmapImagesFile((e.path() / "images.txt").string()).size();
        if (n > most) {
          most = n;
          largest = (e.path() / "images.txt").string();
        }
      }
    ASSERT_FALSE(largest.empty());
    for (const auto& [line, text] : readLines(largest, "images.txt", false, true)) {
      const std::vector<std::string> f = splitFields(text);
      if (f.size() != 10 || f[9].find(".") == std::string::npos) continue;  // the POINTS2D lines
      const std::size_t frame = std::stoul(f[9].substr(0, f[9].find('.')));
      ASSERT_LT(frame, data.frames.size()) << f[9];
      const Mat3 Rw2c = Eigen::Quaterniond(std::stod(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[4])).normalized().toRotationMatrix();
      const Vec3 t(std::stod(f[5]), std::stod(f[6]), std::stod(f[7]));
      std::size_t row = traj.size();
      for (std::size_t k = 0; k < traj.size(); ++k)
        if (std::abs(traj.stamps[k] - data.frames[frame].stamp) < 1e-6) row = k;  // stamps are written with 9 decimals
      ASSERT_LT(row, traj.size()) << "frame " << frame << " has no pose in trajectory.txt";
      EXPECT_LT((traj.position(row) - (-Rw2c.transpose() * t)).norm(), 1e-6 * std::max(1.0, t.norm())) << f[9];
      EXPECT_LT((Mat3(traj.poses[row].block<3, 3>(0, 0)) - Rw2c.transpose()).norm(), 1e-6) << f[9];
      ++checked;
    }
    EXPECT_EQ(checked, data.frames.size());
    // What holds for every COLMAP run (#45: COLMAP's geometric verification is not deterministic,
    // so its accuracy is not the harness's to assert: a run with a 3.07 deg rotation error, sound
    // by every rule, once failed a 3 deg bound here): the trajectory is its model exactly (above),
    // a run flagged DIVERGED has the figures its rule names, and one not flagged has none of them.
    const double ate = m["eval"]["ape"]["translation_m"]["rmse"], rot = m["eval"]["ape"]["rotation_deg"]["rmse"];
    const double extent = m["eval"]["plausibility"]["extent_m"];
    const double scale = m["eval"]["alignment"]["scale"];
    const bool broken =
        ate > kDivergedAteShareOfExtent * extent || rot > kDivergedRotationDeg || scale < 1 / kDegenerateScale || scale > kDegenerateScale;
    EXPECT_EQ(m.contains("diverged"), broken) << "the divergence rule and the figures agree: " << m.dump(2);
    sound += m.contains("diverged") ? 0 : 1;
  }
  std::printf("COLMAP on Castle-simu: %d of 2 runs sound\n", sound);
}

// #45: every column of the tables is the runs' own figure — summary.json, summary.md, tables.md
// and the terminal summary against each run's metrics.json, the mean over the repeats — for the
// figures of the comparison paper and the RPE (its rmse, not its mean).
TEST(Runner, TheTablesColumnsAreTheRunsFigures) {
  const std::string d = scratchDir("runner-columns");
  // A zig-zag of seed x 1 mm on x and 2 mm on z: every figure differs from run to run and from
  // each other (rmse != mean for a pattern of unequal errors).
  const std::string zig =
      "awk -v OFMT=%.9f -v CONVFMT=%.9f -v s=$BENCH_SEED '/^#/ {print; next} {n++; $2 = $2 + (n % 2 ? 1 : -1) * s * 0.001; "
      "$4 = $4 + (n % 3 == 0 ? 2 : -1) * s * 0.002; print}' " +
      tinyDataset() + "/groundtruth.txt > $BENCH_TRAJECTORY";
  const std::string pipes = "  - name: zig\n    type: external\n    params: {command: \"" + zig + "\"}\n";
  const CliRun r = bench({"run", writeConfig(d, config(d + "/results", pipes, "repeats: 3\nseed: 1\n"))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  std::vector<nlohmann::json> m;
  for (int k = 0; k < 3; ++k) m.push_back(metrics(d + "/results/t/runs/tiny/zig/rep-" + std::to_string(k)));
  auto mean = [&](const char* pointer) {
    double s = 0;
    for (const auto& x : m) s += x[nlohmann::json::json_pointer(pointer)].get<double>();
    return s / 3;
  };
  const nlohmann::json summary = nlohmann::json::parse(readFile(d + "/results/t/summary.json"));
  const nlohmann::json& row = *summaryRow(summary, "tiny", "zig");
  const std::vector<std::pair<const char*, const char*>> cols = {{"ate_rmse", "/eval/ape/translation_m/rmse"},
                                                                 {"rpe_translation", "/eval/rpe/translation_m/rmse"},
                                                                 {"rpe_rotation", "/eval/rpe/rotation_deg/rmse"},
                                                                 {"last_translation", "/eval/last_pose/translation_m"},
                                                                 {"pairwise_translation", "/eval/pairwise/translation_m"},
                                                                 {"last_yaw", "/eval/last_pose/yaw_deg"},
                                                                 {"ate_complete", "/eval/completeness/ate_rmse_m"}};
  for (const auto& [key, pointer] : cols) {
    ASSERT_TRUE(row["metrics"].contains(key)) << key;
    EXPECT_NEAR(row["metrics"][key]["mean"].get<double>(), mean(pointer), 1e-12) << key;
  }
  // The RPE's rmse and mean differ here, so reading the wrong one is seen.
  EXPECT_GT(std::abs(mean("/eval/rpe/translation_m/rmse") - mean("/eval/rpe/translation_m/mean")), 1e-5);
  // The text tables print the same numbers at their decimals.
  const std::string md = readFile(d + "/results/t/summary.md"), tables = readFile(d + "/results/t/tables.md");
  EXPECT_NE(md.find(fixed(mean("/eval/rpe/translation_m/rmse"), 4) + " ± "), std::string::npos) << md;
  EXPECT_NE(tables.find(fixed(mean("/eval/ape/translation_m/rmse"), 4) + " ± "), std::string::npos) << tables;
  EXPECT_NE(tables.find(fixed(mean("/eval/pairwise/translation_m"), 4) + " ± "), std::string::npos) << tables;
  // The terminal: ATE, the ATE with lost frames filled, and the frames, as metrics.json has them.
  EXPECT_NE(r.output.find(fixed(mean("/eval/ape/translation_m/rmse"), 4) + " ± "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("20/20"), std::string::npos) << r.output;
}

// #45: a cloud a tenth of the scene away from its reference mesh is DIVERGED with C2M's reason,
// however perfect its trajectory; the same cloud on the mesh is not.
TEST(Runner, ACloudFarFromItsMeshIsDiverged) {
  const std::string d = scratchDir("runner-c2m-diverged");
  const TriangleMesh mesh = readPlyMesh(tinyDataset() + "/mesh.ply");
  Eigen::Vector3d lo = mesh.vertices.front(), hi = lo;
  for (const Vec3& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double extent = (hi - lo).norm();
  PointCloud on, off;
  for (const Vec3& v : mesh.vertices) {
    on.points.emplace_back(v.cast<float>());
    off.points.emplace_back((v + Vec3(0, 0, 0.2 * extent)).cast<float>());  // a fifth of the scene above
  }
  writePly(d + "/on.ply", on);
  writePly(d + "/off.ply", off);
  std::string pipes;
  for (const char* c : {"on", "off"})
    pipes += std::string("  - name: ") + c + "\n    type: external\n    params: {command: 'cp " + tinyDataset() +
             "/groundtruth.txt $BENCH_TRAJECTORY; cp " + d + "/" + c + ".ply $BENCH_CLOUD'}\n";
  const std::string cfg = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: tiny\n    type: tum\n    path: " + tinyDataset() +
                          "\n    reference_mesh: " + tinyDataset() + "/mesh.ply\npipelines:\n" + pipes;
  ASSERT_EQ(bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/log.txt").code, 0);
  const auto a = metrics(d + "/results/t/runs/tiny/on/rep-0"), b = metrics(d + "/results/t/runs/tiny/off/rep-0");
  EXPECT_FALSE(a.contains("diverged")) << a["diverged"];
  ASSERT_TRUE(b.contains("diverged")) << b.dump(1);
  EXPECT_NE(b["diverged"].get<std::string>().find("the C2M median"), std::string::npos) << b["diverged"];
  EXPECT_LT(b["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-6);  // the trajectory is perfect
}

// #45: an external program is given images that match the intrinsics it is given — converted
// copies at the resized size when the dataset is resized, never the originals with a resized K.
TEST(Runner, ExternalProgramsGetTheImagesTheirIntrinsicsDescribe) {
  const std::string d = scratchDir("runner-external-resize");
  // The program writes the first image's size (from its PNG header) and the K it was given.
  const std::string probe = writeText(d, "probe.py",
                                      "import os, struct\n"
                                      "frames = [l.split() for l in open(os.environ['BENCH_FRAMES'])]\n"
                                      "with open(frames[0][1], 'rb') as f: w, h = struct.unpack('>II', f.read(24)[16:24])\n"
                                      "k = open(os.environ['BENCH_INTRINSICS']).read().split()\n"
                                      "open(os.environ['BENCH_OUT'] + '/sizes.txt', 'w').write('%d %d %s %s\\n' % (w, h, k[4], k[5]))\n");
  const std::string pipes = "  - name: probe\n    type: external\n    params: {command: '/usr/bin/python3 " + probe + "; cp " + tinyDataset() +
                            "/groundtruth.txt $BENCH_TRAJECTORY'}\n";
  const std::string cfg = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: tiny\n    type: tum\n    path: " + tinyDataset() +
                          "\n    resize: 0.5\npipelines:\n" + pipes;
  ASSERT_EQ(bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/log.txt").code, 0) << readFile(d + "/log.txt");
  const std::vector<std::string> f = splitFields(readFile(d + "/results/t/runs/tiny/probe/rep-0/sizes.txt"));
  ASSERT_EQ(f.size(), 4u);
  EXPECT_EQ(f[0], f[2]) << "the image's width is the K's";
  EXPECT_EQ(f[1], f[3]) << "the image's height is the K's";
  EXPECT_EQ(f[0], "160") << "half of the corridor's 320";
}

TEST(Runner, CloudsAreMeasuredAgainstTheReferenceMesh) {
  // The RGB-D map (metric, in the first camera's frame) and the SfM map (arbitrary scale) are
  // both brought into the ground-truth frame by the trajectory's Sim(3) and measured by C2M.
  const std::string d = scratchDir("runner-c2m");
  const std::string pipes = "  - name: rgbd\n    type: rgbd\n  - name: sfm\n    type: sfm\n    params: {max_keypoints: 1500}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  // Dense RGB-D map: 90 % within 10 cm. Sparse monocular map of this tiny, fast walk at 320x240
  // (it has far, poorly triangulated points): 90 % within 50 cm.
  for (const auto& [p, slot] : {std::pair<const char*, int>{"rgbd", 0}, {"sfm", 2}}) {
    const std::string run = d + "/results/t/runs/tiny/" + p + "/rep-0";
    const auto m = metrics(run);
    ASSERT_TRUE(m.contains("c2m")) << p << ": " << m.dump(2);
    EXPECT_GT(m["c2m"]["within"][slot]["share"].get<double>(), 0.9) << p;
    EXPECT_LT(m["c2m"]["median_abs_m"].get<double>(), 0.05) << p;
    EXPECT_TRUE(fs::exists(run + "/cloud_c2m.ply"));
    EXPECT_TRUE(fs::exists(run + "/cloud_c2m_colored.ply"));
  }
  // The summary carries each run's figure (one repeat: the mean is the run's).
  const auto summary = nlohmann::json::parse(readFile(d + "/results/t/summary.json"));
  for (const char* p : {"rgbd", "sfm"}) {
    const nlohmann::json* row = summaryRow(summary, "tiny", p);
    ASSERT_NE(row, nullptr);
    const auto m = metrics(d + "/results/t/runs/tiny/" + std::string(p) + "/rep-0");
    EXPECT_EQ((*row)["metrics"]["c2m_within_0.1"]["mean"].get<double>(), m["c2m"]["within"][0]["share"].get<double>()) << p;
    EXPECT_EQ((*row)["metrics"]["c2m_mean"]["mean"].get<double>(), m["c2m"]["mean_abs_m"].get<double>()) << p;
  }
  // Figures of this results folder: bar charts, trajectory overlays, C2M histograms, PDF and PNG.
  const CliRun f = bench({"report", d + "/results/t", "--figures", d + "/figures"}, d + "/report.log");
  ASSERT_EQ(f.code, 0) << f.output;
  for (const char* name : {"bars_ate_rmse", "trajectory_tiny", "registration_tiny", "c2m_tiny_rgbd"})
    for (const char* ext : {".pdf", ".png"}) {
      const std::string file = d + "/figures/" + name + ext;
      ASSERT_TRUE(fs::exists(file)) << file;
      EXPECT_GT(fs::file_size(file), 1000u) << file;
    }
  const std::string pdf = readFile(d + "/figures/bars_ate_rmse.pdf");
  std::size_t pages = 0;
  for (std::size_t at = pdf.find("/Type /Page"); at != std::string::npos; at = pdf.find("/Type /Page", at + 1))
    pages += pdf.compare(at, 12, "/Type /Pages") != 0;
  EXPECT_EQ(pages, 1u);
  EXPECT_TRUE(fs::exists(d + "/results/t/runs/tiny/rgbd/rep-0/trajectory_aligned.txt"));
}

TEST(Runner, JobsRunIndependentRunsAtOnce) {
  const std::string d = scratchDir("runner-jobs");
  const std::string gt = tinyDataset() + "/groundtruth.txt";
  std::string pipes;
  for (int i = 0; i < 4; ++i)
    pipes += "  - name: p" + std::to_string(i) +
             "\n    type: external\n    threads: 1\n    params: {command: 'date +%s.%N > $BENCH_OUT/start; sleep 1; "
             "cp " +
             gt + " $BENCH_TRAJECTORY; date +%s.%N > $BENCH_OUT/end'}\n";
  const CliRun r = bench({"run", "--jobs", "2", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt", {"BENCH_TRACE_LOADS=1"});
  ASSERT_EQ(r.code, 0) << r.output;
  // The dataset is read once by `bench run` (not again by each run's parent for its evaluation),
  // and once by each run's own process.
  const auto reads = [](const std::string& log) {
    int n = 0;
    for (std::size_t at = log.find("bench: dataset 'tiny' read"); at != std::string::npos; at = log.find("bench: dataset 'tiny' read", at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(reads(r.output), 1) << r.output;
  std::vector<std::pair<double, double>> spans;
  for (int i = 0; i < 4; ++i) {
    const std::string run = d + "/results/t/runs/tiny/p" + std::to_string(i) + "/rep-0";
    EXPECT_EQ(metrics(run)["status"], "ok");
    EXPECT_EQ(reads(readFile(run + "/log.txt")), 1) << "the run's own process";
    spans.emplace_back(std::stod(readFile(run + "/start")), std::stod(readFile(run + "/end")));
  }
  // Two single-threaded runs overlapped in time; never more than two at once.
  int overlaps = 0;
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) overlaps += spans[i].first < spans[j].second && spans[j].first < spans[i].second;
  EXPECT_GE(overlaps, 2);
  for (const auto& a : spans) {
    int at_once = 0;
    for (const auto& b : spans) at_once += b.first <= a.first && a.first < b.second;
    EXPECT_LE(at_once, 2);
  }
  EXPECT_NE(readFile(d + "/results/t/summary.md").find("| tiny | p3 | 1/1 |"), std::string::npos);
}

TEST(Runner, GeoreferencedDatasetsExportWgs84AndEcef) {
  const std::string d = scratchDir("runner-geo");
  const std::string gt = tinyDataset() + "/groundtruth.txt";
  const std::string cfg = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: tiny\n    type: tum\n    path: " + tinyDataset() +
                          "\n    georef: {lat: 46.52, lon: 6.57, height: 400, yaw: 15}\npipelines:\n  - name: perfect\n    type: external\n"
                          "    params: {command: 'cp " +
                          gt + " $BENCH_TRAJECTORY'}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string run = d + "/results/t/runs/tiny/perfect/rep-0";
  const auto g = nlohmann::json::parse(readFile(run + "/trajectory_wgs84.geojson"));
  EXPECT_EQ(g["features"].size(), 2u);
  // The last pose of the walk, off the origin, against the textbook formulas (tests/test_geodesy.h).
  const Trajectory walk = readTrajectory(gt);
  const Vec3 last = walk.position(walk.size() - 1);
  ASSERT_GT(last.head<2>().norm(), 0.5);
  const Eigen::Vector3d ecef = testgeo::localToEcef(46.52, 6.57, 400, 15, last);
  const Eigen::Vector3d geo = testgeo::ecefToGeodetic(ecef);
  for (const auto& f : g["features"]) {
    const auto& c = f["geometry"]["coordinates"];
    ASSERT_EQ(c.size(), walk.size());
    EXPECT_NEAR(c.back()[0].get<double>(), geo[1], 1e-7);  // [lon, lat, height]
    EXPECT_NEAR(c.back()[1].get<double>(), geo[0], 1e-7);
    EXPECT_NEAR(c.back()[2].get<double>(), geo[2], 1e-3);
  }
  const auto rows = readLines(run + "/trajectory_ecef.txt", "ECEF", false, false);
  ASSERT_EQ(rows.size(), walk.size());
  const std::vector<std::string> f = splitFields(rows.back().second);
  ASSERT_EQ(f.size(), 4u) << rows.back().second;
  EXPECT_LT((Eigen::Vector3d(std::stod(f[1]), std::stod(f[2]), std::stod(f[3])) - ecef).norm(), 1e-3) << rows.back().second;
  const std::string kml = readFile(run + "/trajectory.kml");
  char lonlat[64];
  std::snprintf(lonlat, sizeof lonlat, "%.6f", geo[1]);
  EXPECT_NE(kml.find(lonlat), std::string::npos) << "the last point's longitude in the KML";
  EXPECT_LT(metrics(run)["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-6);  // errors stay local
}

TEST(Runner, MissingColmapIsAClearFailure) {
  const std::string d = scratchDir("runner-nocolmap");
  const std::string pipes = "  - name: colmap\n    type: colmap\n    params: {binary: /no/such/colmap}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  EXPECT_EQ(r.code, 1);
  const auto m = metrics(d + "/results/t/runs/tiny/colmap/rep-0");
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["error"].get<std::string>().find("Debian package 'colmap'"), std::string::npos) << m.dump(2);
}

// What a pipeline needs of a dataset is checked for every pair before any run: rgbd and the
// tracker's model+vo on data without depth, named together, and nothing runs — nor is anything
// locked, written or generated (the synthetic dataset of the failing config is not made); with
// `only:` the rest of the matrix runs.
TEST(Runner, PipelineRequirementsAreCheckedForEveryPairBeforeAnyRun) {
  const std::string d = scratchDir("runner-requirements");
  layouts::writeEuroc(d + "/mav", 6);  // monocular: no depth
  const std::string head = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: mav\n    type: euroc\n    path: " + d +
                           "/mav\n"
                           "  - name: tiny\n    type: tum\n    path: " +
                           generatedCorridorFolder("runner-requirements-data", 16, 320, 240) + "\npipelines:\n";
  const std::string pipes = "  - name: rgbd\n    type: rgbd\n  - name: vo\n    type: tracker\n    params: {mode: vo-only}\n";
  const std::string synthetic = "  - name: made\n    type: synthetic\n    synthetic: {frames: 8, width: 160, height: 120}\n";
  const std::string failing = head.substr(0, head.find("pipelines:\n")) + synthetic + "pipelines:\n";
  const CliRun r = bench({"run", "--quiet", writeText(d, "c.yaml", failing + pipes)}, d + "/log.txt");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(d + "/results")) << "nothing locked, written or generated before the requirements are checked";
  EXPECT_NE(r.output.find("dataset 'mav' / pipeline 'rgbd': dataset 'mav' has no depth"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("dataset 'mav' / pipeline 'vo': the vo-only mode needs depth"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("dataset 'tiny' /"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(d + "/results/t/runs")) << "no run started";
  const CliRun ok = bench({"run", "--quiet", writeText(d, "c.yaml", head + "  - name: rgbd\n    type: rgbd\n    only: [tiny]\n")}, d + "/log2.txt");
  EXPECT_EQ(ok.code, 0) << ok.output;
  EXPECT_TRUE(fs::exists(d + "/results/t/runs/tiny/rgbd/rep-0/metrics.json"));
}

// bench eval as a command: each option changes what it must, and the figures are the library's.
// The estimate is the ground truth in another frame (a similarity away), with noise and a
// camera-side rotation, so that an option the command ignored would show.
TEST(Runner, BenchEvalCommandLine) {
  const std::string d = scratchDir("runner-eval");
  const std::string gt_file = tinyDataset() + "/groundtruth.txt";
  const Trajectory gt = readTrajectory(gt_file);
  Trajectory est = gt;
  Sim3 S;
  S.R = Eigen::AngleAxisd(0.9, Vec3(0.3, 1, -0.2).normalized()).toRotationMatrix();
  S.t = Vec3(2, -1, 0.5);
  S.s = 0.5;
  const Mat3 X = Eigen::AngleAxisd(0.05, Vec3(1, 0.2, 0).normalized()).toRotationMatrix();  // 2.9 deg, camera side
  for (std::size_t i = 0; i < est.size(); ++i) {
    Pose& p = est.poses[i];
    p.block<3, 1>(0, 3) += Vec3(0.004 * std::sin(1.7 * i), 0.003 * std::cos(2.3 * i), 0.002 * std::sin(0.7 * i));
    p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * X;
    p = S.apply(p);
  }
  const std::string est_file = d + "/est.txt";
  writeTum(est_file, est);
  auto cli = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args = {"eval", "--gt", gt_file, "--est", est_file, "--json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliRun r = bench(args, d + "/" + name + ".log");
    EXPECT_EQ(r.code, 0) << r.output;
    return nlohmann::json::parse(r.output.substr(r.output.find('{')));
  };
  auto expectSame = [](const nlohmann::json& j, const EvalResult& lib, const std::string& what) {
    EXPECT_NEAR(j["ape"]["translation_m"]["rmse"].get<double>(), lib.ape_translation.rmse, 1e-9) << what;
    EXPECT_NEAR(j["ape"]["rotation_deg"]["mean"].get<double>(), lib.ape_rotation_deg.mean, 1e-7) << what;
    EXPECT_NEAR(j["alignment"]["scale"].get<double>(), lib.alignment.s, 1e-9) << what;
    EXPECT_NEAR(j["rpe"]["translation_m"]["rmse"].get<double>(), lib.rpe_translation->rmse, 1e-9) << what;
    EXPECT_EQ(j["rpe"]["pairs"].get<std::size_t>(), lib.rpe_pairs) << what;
    EXPECT_EQ(j["association"]["matched"].get<std::size_t>(), lib.matched) << what;
  };
  // The file is written with 9 digits: the library evaluates what the command reads.
  const Trajectory est_read = readTrajectory(est_file);
  EvalOptions o;
  const nlohmann::json sim3 = cli({}, "sim3");
  expectSame(sim3, evaluate(gt, est_read, o), "sim3");
  EXPECT_NEAR(sim3["alignment"]["scale"].get<double>(), 2.0, 0.01);
  EXPECT_LT(sim3["ape"]["translation_m"]["rmse"].get<double>(), 0.006);
  EXPECT_NEAR(sim3["rotation_offset"]["camera_offset_deg"].get<double>(), 0.05 * 180 / M_PI, 0.05);  // 20 noisy poses
  o.alignment = Alignment::Se3;
  const nlohmann::json se3 = cli({"--align", "se3"}, "se3");
  expectSame(se3, evaluate(gt, est_read, o), "se3");
  EXPECT_EQ(se3["alignment"]["scale"].get<double>(), 1.0);
  EXPECT_GT(se3["ape"]["translation_m"]["rmse"].get<double>(), 0.1) << "a rigid fit cannot undo the half scale";
  o = EvalOptions();
  o.rotation_offset = RotationOffset::Estimate;
  o.rotation_fit = RotationFit::Orientations;
  const nlohmann::json both = cli({"--rotation-offset", "estimate", "--align-rotation", "orientations"}, "offsets");
  expectSame(both, evaluate(gt, est_read, o), "offsets");
  EXPECT_LT(both["ape"]["rotation_deg"]["mean"].get<double>(), 0.05);
  EXPECT_GT(sim3["ape"]["rotation_deg"]["mean"].get<double>(), 2.5);
  EXPECT_EQ(both["alignment"]["rotation_fit"], "orientations");
  EXPECT_TRUE(both["rotation_offset"]["removed"].get<bool>());
  o = EvalOptions();
  o.robust.method = RobustMethod::Ransac;
  const nlohmann::json robust = cli({"--robust", "ransac"}, "robust");
  expectSame(robust, evaluate(gt, est_read, o), "robust ransac");
  EXPECT_EQ(robust["alignment"]["robust"]["method"], "ransac");
  EXPECT_GT(robust["alignment"]["robust"]["inlier_share"].get<double>(), 0.5);
  o.robust.method = RobustMethod::Huber;
  o.robust.threshold = 0.002;
  const nlohmann::json huber = cli({"--robust", "huber", "--robust-threshold", "0.002"}, "huber");
  expectSame(huber, evaluate(gt, est_read, o), "robust huber");
  EXPECT_EQ(huber["alignment"]["robust"]["threshold_m"].get<double>(), 0.002);
  o = EvalOptions();
  o.time_offset = EvalOptions::TimeOffset::Estimate;
  o.offset_range = 0.1;
  const nlohmann::json offset = cli({"--time-offset", "estimate", "--offset-range", "0.1"}, "offset");
  expectSame(offset, evaluate(gt, est_read, o), "time offset estimate");
  EXPECT_NEAR(offset["time_offset"]["offset_s"].get<double>(), 0.0, 0.005) << "the same clock";
  EXPECT_GT(offset["time_offset"]["curve"].size(), 5u);
  o = EvalOptions();
  o.time_offset = EvalOptions::TimeOffset::Given;
  o.time_offset_s = 0.004;
  const nlohmann::json given = cli({"--time-offset", "0.004"}, "offset-given");
  expectSame(given, evaluate(gt, est_read, o), "time offset given");
  EXPECT_EQ(given["time_offset"]["mode"], "given");
  o = EvalOptions();
  o.n_to_align = 5;
  o.rpe.delta = 3;
  expectSame(cli({"--n-to-align", "5", "--delta", "3"}, "n5"), evaluate(gt, est_read, o), "n-to-align 5, delta 3");
  o = EvalOptions();
  o.association = AssociationMode::Tum;
  o.max_diff = 0.02;
  o.rpe.delta = 0.2;
  o.rpe.unit = DeltaUnit::Meters;
  o.rpe.all_pairs = true;
  o.rpe.rel_tol = 0.5;
  expectSame(cli({"--association", "tum", "--max-diff", "0.02", "--delta", "0.2", "--delta-unit", "m", "--all-pairs", "--rel-tol", "0.5"}, "metres"),
             evaluate(gt, est_read, o), "metres, all pairs, rel_tol");
  // Text output: the same figure, printed.
  const CliRun text = bench({"eval", "--gt", gt_file, "--est", est_file}, d + "/text.log");
  ASSERT_EQ(text.code, 0);
  char rmse[32];
  std::snprintf(rmse, sizeof rmse, "%12.9f", sim3["ape"]["translation_m"]["rmse"].get<double>());
  EXPECT_NE(text.output.find(std::string("APE translation (m)    ") + rmse), std::string::npos) << text.output;
  std::snprintf(rmse, sizeof rmse, "%.4f", sim3["rotation_offset"]["camera_offset_deg"].get<double>());
  EXPECT_NE(text.output.find(std::string("constant camera-side offset ") + rmse + " deg"), std::string::npos) << text.output;
  // Bad input: exit 2 naming the file; no overlap in time; a bad option value.
  std::ofstream(d + "/bad.txt") << "1 2 3\n";
  const CliRun bad = bench({"eval", "--gt", gt_file, "--est", d + "/bad.txt"}, d + "/bad.log");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("bad.txt"), std::string::npos) << bad.output;
  std::ofstream(d + "/late.txt") << "5000 0 0 0 0 0 0 1\n5001 0 0 0 0 0 0 1\n5002 1 0 0 0 0 0 1\n";
  const CliRun late = bench({"eval", "--gt", gt_file, "--est", d + "/late.txt"}, d + "/late.log");
  EXPECT_EQ(late.code, 2);
  EXPECT_NE(late.output.find("no overlap"), std::string::npos) << late.output;
  const CliRun sideways = bench({"eval", "--gt", gt_file, "--est", est_file, "--align-rotation", "sideways"}, d + "/sideways.log");
  EXPECT_EQ(sideways.code, 2);
  EXPECT_NE(sideways.output.find("align_rotation must be positions or orientations"), std::string::npos) << sideways.output;
  // The flags are the evaluation options' table: its ranges, and the options a config has.
  const CliRun negative = bench({"eval", "--gt", gt_file, "--est", est_file, "--max-diff", "-1"}, d + "/negative.log");
  EXPECT_EQ(negative.code, 2);
  EXPECT_NE(negative.output.find("--max-diff: max_diff must be at least 0, not -1"), std::string::npos) << negative.output;
  o = EvalOptions();
  o.pose_auc = true;
  o.auc_thresholds_m = {0.001, 0.003};
  const nlohmann::json auc = cli({"--pose-auc", "--pose-auc-thresholds-m", "0.001,0.003"}, "auc");
  expectSame(auc, evaluate(gt, est_read, o), "pose AUC thresholds");
  EXPECT_EQ(auc["pose_auc"]["absolute"]["thresholds_m"], nlohmann::json({0.001, 0.003})) << auc["pose_auc"].dump();
}

// A pipeline whose camera is 5 degrees off the ground truth's body frame: the warning reaches
// metrics.json, summary.json, summary.md and tables.md; with rotation_offset: estimate the offset
// is removed and the warning goes.
TEST(Runner, RotationWarningReachesTheTablesAndTheOffsetCanBeRemoved) {
  const std::string d = scratchDir("runner-rotwarn");
  Trajectory est = readTrajectory(tinyDataset() + "/groundtruth.txt");
  const Mat3 X = Eigen::AngleAxisd(5.0 * M_PI / 180, Vec3(0.2, 1, 0.1).normalized()).toRotationMatrix();
  for (Pose& p : est.poses) p.block<3, 3>(0, 0) = p.block<3, 3>(0, 0) * X;
  writeTum(d + "/offset.txt", est);
  const std::string pipes = "  - name: offset\n    type: external\n    params: {command: 'cp " + d + "/offset.txt $BENCH_TRAJECTORY'}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/offset/rep-0");
  EXPECT_NEAR(m["eval"]["ape"]["rotation_deg"]["mean"].get<double>(), 5.0, 1e-3);
  EXPECT_NEAR(m["eval"]["rotation_offset"]["camera_offset_deg"].get<double>(), 5.0, 1e-3);
  ASSERT_EQ(m["eval"]["warnings"].size(), 1u) << m["eval"].dump(2);
  const std::string warning = m["eval"]["warnings"][0];
  EXPECT_NE(warning.find("absolute rotation errors (mean 5 deg)"), std::string::npos) << warning;
  const auto summary = nlohmann::json::parse(readFile(d + "/results/t/summary.json"));
  ASSERT_EQ(summary["rows"][0]["warnings"].size(), 1u) << summary.dump(2);
  EXPECT_EQ(summary["rows"][0]["warnings"][0]["warning"], warning);
  for (const char* file : {"summary.md", "tables.md"}) {
    const std::string md = readFile(d + "/results/t/" + file);
    EXPECT_NE(md.find("## Warnings"), std::string::npos) << file << "\n" << md;
    EXPECT_NE(md.find("tiny / offset"), std::string::npos) << file;
  }
  EXPECT_NE(readFile(d + "/results/t/index.html").find("id=\"warnings\""), std::string::npos);
  // Removed: the errors are the positions' alone, no warning.
  const std::string d2 = d + "/removed";
  fs::create_directories(d2);
  const CliRun r2 =
      bench({"run", "--quiet", writeConfig(d2, config(d2 + "/results", pipes, "evaluation: {rotation_offset: estimate}\n"))}, d2 + "/log.txt");
  ASSERT_EQ(r2.code, 0) << r2.output;
  const auto m2 = metrics(d2 + "/results/t/runs/tiny/offset/rep-0");
  EXPECT_LT(m2["eval"]["ape"]["rotation_deg"]["mean"].get<double>(), 1e-4);
  EXPECT_TRUE(m2["eval"]["rotation_offset"]["removed"].get<bool>());
  EXPECT_TRUE(m2["eval"]["warnings"].empty());
  EXPECT_EQ(readFile(d2 + "/results/t/summary.md").find("## Warnings"), std::string::npos);
  // A value it does not know names the line.
  const CliRun bad = bench({"run", writeConfig(d2, config(d2 + "/results", pipes, "evaluation:\n  rotation_offset: guess\n"))}, d2 + "/bad.txt");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("config.yaml:5: evaluation.rotation_offset: rotation_offset must be none or estimate, not 'guess'"), std::string::npos)
      << bad.output;
  const CliRun bad2 = bench({"run", writeConfig(d2, config(d2 + "/results", pipes, "evaluation:\n  alignment_robust: lmeds\n"))}, d2 + "/bad2.txt");
  EXPECT_EQ(bad2.code, 2);
  EXPECT_NE(bad2.output.find("config.yaml:5: evaluation.alignment_robust: alignment_robust must be none, ransac or huber"), std::string::npos)
      << bad2.output;
  const CliRun bad3 =
      bench({"run", writeConfig(d2, config(d2 + "/results", pipes, "evaluation:\n  alignment_robust: ransac\n  align_rotation: orientations\n"))},
            d2 + "/bad3.txt");
  EXPECT_EQ(bad3.code, 2);
  EXPECT_NE(bad3.output.find("alignment_robust fits the rotation on positions"), std::string::npos) << bad3.output;
}

// The opt-in evaluation figures (#17) reach metrics.json and, as columns of their own, the
// summary and tables.md; a run without them has no such column (not a zero).
TEST(Runner, OptInEvaluationFiguresReachTheTables) {
  const std::string d = scratchDir("runner-optin");
  // The walk with its last 4 frames lost.
  const Trajectory gt = readTrajectory(tinyDataset() + "/groundtruth.txt");
  Trajectory lost;
  for (std::size_t i = 0; i + 4 < gt.size(); ++i) lost.push(gt.stamps[i], gt.poses[i]);
  writeTum(d + "/lost.txt", lost);
  const std::string pipes = "  - name: lost\n    type: external\n    params: {command: 'cp " + d + "/lost.txt $BENCH_TRAJECTORY'}\n";
  const std::string eval =
      "evaluation: {pose_auc: true, completeness: true, alignment_robust: ransac, time_offset: estimate, "
      "offset_range: 0.05, relative_lengths: auto}\n";
  const CliRun r = bench({"run", "--quiet", writeConfig(d, config(d + "/results", pipes, eval))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto m = metrics(d + "/results/t/runs/tiny/lost/rep-0");
  const auto& e = m["eval"];
  EXPECT_EQ(e["completeness"]["filled_frames"], 4);
  EXPECT_GT(e["completeness"]["ate_rmse_m"].get<double>(), 0.01);
  EXPECT_NEAR(e["completeness"]["coverage_at"]["0.05"].get<double>(), 16.0 / 20, 1e-12);
  EXPECT_NEAR(e["pose_auc"]["absolute"]["auc_at"]["0.05"].get<double>(), 80.0, 1e-6) << "16 of 20 frames exact";
  EXPECT_NEAR(std::abs(e["time_offset"]["offset_s"].get<double>()), 0.0, 0.005);
  EXPECT_EQ(e["alignment"]["robust"]["method"], "ransac");
  EXPECT_EQ(e["relative_lengths"].size(), 5u);
  const auto summary = nlohmann::json::parse(readFile(d + "/results/t/summary.json"));
  const nlohmann::json* row = summaryRow(summary, "tiny", "lost");
  ASSERT_NE(row, nullptr);
  for (const auto& [key, value] : std::vector<std::pair<std::string, double>>{{"ate_complete", e["completeness"]["ate_rmse_m"]},
                                                                              {"coverage_0.05", 0.8},
                                                                              {"pose_auc_5cm", 80.0},
                                                                              {"pose_auc_5deg", e["pose_auc"]["relative"]["auc_at"]["5"]},
                                                                              {"ate_inliers", e["ape"]["translation_m_inliers"]["rmse"]},
                                                                              {"time_offset", e["time_offset"]["offset_s"]},
                                                                              {"rpe_lengths", e["relative_lengths_mean_percent"]}}) {
    ASSERT_TRUE((*row)["metrics"].contains(key)) << key;
    EXPECT_NEAR((*row)["metrics"][key]["mean"].get<double>(), value, 1e-9) << key;
  }
  const std::string tables = readFile(d + "/results/t/tables.md");
  for (const char* h : {"ATE rmse, lost frames filled (ETH3D) (m)", "Pose AUC at 5 cm (absolute) (%)", "Share of all frames within 5 cm"})
    EXPECT_NE(tables.find(h), std::string::npos) << h << "\n" << tables;
  // The report has them too, and the figures a box plot per sub-trajectory length.
  // (20 frames ~0.3 m apart: the shortest auto lengths find no end within 0.2 x their length.)
  const nlohmann::json* with_pairs = nullptr;
  for (const auto& l : e["relative_lengths"])
    if (l["pairs"].get<int>() > 0 && !with_pairs) with_pairs = &l;
  ASSERT_NE(with_pairs, nullptr) << e["relative_lengths"].dump();
  const auto& box = (*with_pairs)["translation_percent_box"];
  ASSERT_EQ(box.size(), 5u);
  for (int k = 0; k < 4; ++k) EXPECT_LE(box[k].get<double>(), box[k + 1].get<double>());
  EXPECT_NEAR(box[2].get<double>(), (*with_pairs)["translation_percent"]["median"].get<double>(), 1e-12);
  const CliRun report = bench({"report", d + "/results/t", "--figures", d + "/figures"}, d + "/report.log");
  ASSERT_EQ(report.code, 0) << report.output;
  EXPECT_NE(report.output.find("## Pose AUC at 5 deg (relative) (%)"), std::string::npos) << report.output;
  for (const char* ext : {".pdf", ".png"}) {
    const std::string f = d + "/figures/relative_lengths_tiny" + ext;
    ASSERT_TRUE(fs::exists(f)) << f;
    EXPECT_GT(fs::file_size(f), 1000u);
  }
  // A plain run: no such figure, no such table.
  const std::string d2 = d + "/plain";
  fs::create_directories(d2);
  ASSERT_EQ(bench({"run", "--quiet", writeConfig(d2, config(d2 + "/results", pipes))}, d2 + "/log.txt").code, 0);
  EXPECT_EQ(readFile(d2 + "/results/t/tables.md").find("Pose AUC"), std::string::npos);
  EXPECT_FALSE(metrics(d2 + "/results/t/runs/tiny/lost/rep-0")["eval"].contains("pose_auc"));
}

// What the config says reaches the runs and the tables: seeds seed + repeat, the frame range,
// the intrinsics override scaled by resize, model_transform on the reference mesh, and the mean
// and sample std over the real repeats in summary.json, summary.md, tables.md and bench report.
TEST(Runner, ConfigEffectsReachTheRunsAndTheTables) {
  const std::string d = scratchDir("runner-effects");
  // The mesh written in a "model" frame T away, and a cloud on the mesh in the world frame.
  const TriangleMesh mesh = readPlyMesh(tinyDataset() + "/mesh.ply");
  const Pose T = poseFromQuaternion(Vec3(0.5, -1.0, 0.2), 0.1, 0.2, -0.3, 0.9);
  TriangleMesh model = mesh;
  for (Vec3& v : model.vertices) v = inverseRigid(T).block<3, 3>(0, 0) * v + inverseRigid(T).block<3, 1>(0, 3);
  writePly(d + "/model-frame.ply", model);
  PointCloud cloud;
  for (const Vec3& v : mesh.vertices) cloud.points.emplace_back(v.cast<float>());
  writePly(d + "/cloud.ply", cloud);
  // The estimate: the ground truth with a zig-zag of seed x 0.1 mm on x, so that every repeat differs.
  const std::string zig =
      "awk -v OFMT=%.9f -v CONVFMT=%.9f -v s=$BENCH_SEED -v a=AMP '/^#/ {print; next} {n++; $2 = $2 + (n % 2 ? 1 : -1) * s * a; print}' " +
      tinyDataset() +
      "/groundtruth.txt > $BENCH_TRAJECTORY; echo $BENCH_SEED > $BENCH_OUT/seed; cp $BENCH_INTRINSICS $BENCH_OUT/k.txt; "
      "cp $BENCH_FRAMES $BENCH_OUT/frames.txt; cp " +
      d + "/cloud.ply $BENCH_CLOUD";
  auto pipeline = [&](const std::string& name, const std::string& amp) {
    std::string c = zig;
    c.replace(c.find("AMP"), 3, amp);
    return "  - name: " + name + "\n    type: external\n    params: {command: \"" + c + "\"}\n";
  };
  const std::string cfg = "name: t\noutput: " + d +
                          "/results\nrepeats: 3\nseed: 10\ndatasets:\n"
                          "  - {name: moved, type: tum, path: " +
                          tinyDataset() +
                          ", frames: [2, 14], resize: 0.5, intrinsics: [400, 410, 150, 110], "
                          "reference_mesh: " +
                          d +
                          "/model-frame.ply, model_transform: [0.5, -1.0, 0.2, 0.1, 0.2, -0.3, 0.9]}\n"
                          "  - {name: unmoved, type: tum, path: " +
                          tinyDataset() + ", reference_mesh: " + d +
                          "/model-frame.ply}\n"
                          "pipelines:\n" +
                          pipeline("zig", "0.0001") + pipeline("zag", "0.0003");
  const CliRun r = bench({"run", "--quiet", writeConfig(d, cfg)}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/t/runs/";
  const Trajectory gt = readTrajectory(tinyDataset() + "/groundtruth.txt");
  std::vector<double> ate;
  for (int rep = 0; rep < 3; ++rep) {
    const std::string run = runs + "moved/zig/rep-" + std::to_string(rep);
    EXPECT_EQ(trim(readFile(run + "/seed")), std::to_string(10 + rep));
    const auto m = metrics(run);
    EXPECT_EQ(m["seed"], 10 + rep);
    // Frames 2..14 of 20: 13 frames asked for, 13 matched, the ground truth of that span only.
    EXPECT_EQ(readLines(run + "/frames.txt", "frames", false, false).size(), 13u);
    EXPECT_EQ(m["eval"]["association"]["matched"], 13);
    EXPECT_EQ(m["eval"]["registered"]["fraction"], 1.0);
    EXPECT_EQ(readTrajectory(run + "/groundtruth_matched.txt").stamps.front(), gt.stamps[2]);
    // The override, then the resize: 400 x 0.5, (150 + 0.5) x 0.5 - 0.5, the image 160 x 120.
    EXPECT_EQ(splitFields(readLines(run + "/k.txt", "k", false, false)[0].second),
              (std::vector<std::string>{"200", "205", "74.75", "54.75", "160", "120"}));
    // The figure is the evaluator's on the run's own trajectory.
    Trajectory ref;
    for (std::size_t i = 2; i <= 14; ++i) ref.push(gt.stamps[i], gt.poses[i]);
    ate.push_back(evaluate(ref, readTrajectory(run + "/trajectory.txt"), EvalOptions()).ape_translation.rmse);
    EXPECT_NEAR(m["eval"]["ape"]["translation_m"]["rmse"].get<double>(), ate.back(), 1e-12);
    // model_transform puts the mesh where the cloud is: C2M ~ 0 (0.1 mm: the cloud goes through the
    // zig-zag estimate's own Sim(3) and float storage; without the transform, metres).
    EXPECT_LT(m["c2m"]["max_abs_m"].get<double>(), 1e-3) << m["c2m"].dump();
  }
  EXPECT_GT(ate[2], ate[0] * 1.1) << "the seeds reached the command";
  EXPECT_GT(metrics(runs + "unmoved/zig/rep-0")["c2m"]["median_abs_m"].get<double>(), 0.1) << "without model_transform the mesh is elsewhere";
  // Mean and sample std over the three repeats, in every table.
  const double mean = (ate[0] + ate[1] + ate[2]) / 3;
  double var = 0;
  for (double x : ate) var += (x - mean) * (x - mean);
  const double sd = std::sqrt(var / 2);
  const auto summary = nlohmann::json::parse(readFile(d + "/results/t/summary.json"));
  const nlohmann::json* row = summaryRow(summary, "moved", "zig");
  ASSERT_NE(row, nullptr);
  EXPECT_EQ((*row)["ok"], 3);
  EXPECT_NEAR((*row)["metrics"]["ate_rmse"]["mean"].get<double>(), mean, 1e-12);
  EXPECT_NEAR((*row)["metrics"]["ate_rmse"]["std"].get<double>(), sd, 1e-12);
  EXPECT_EQ((*row)["metrics"]["ate_rmse"]["n"], 3);
  const std::string cell = fixed(mean, 4) + " ± " + fixed(sd, 4);
  EXPECT_NE(readFile(d + "/results/t/summary.md").find(cell), std::string::npos) << cell << "\n" << readFile(d + "/results/t/summary.md");
  EXPECT_NE(readFile(d + "/results/t/tables.md").find(cell), std::string::npos) << cell << "\n" << readFile(d + "/results/t/tables.md");
  // bench report: csv with the same mean and std, the relative table against --reference, Wilcoxon.
  const CliRun csv = bench({"report", d + "/results/t", "--format", "csv"}, d + "/csv.log");
  ASSERT_EQ(csv.code, 0) << csv.output;
  char line[128];
  std::snprintf(line, sizeof line, "moved,%.6g,%.6g,ok,", mean, sd);
  EXPECT_NE(csv.output.find(line), std::string::npos) << line << "\n" << csv.output;
  const CliRun md = bench({"report", d + "/results/t", "--reference", "zag"}, d + "/md.log");
  ASSERT_EQ(md.code, 0) << md.output;
  EXPECT_NE(md.output.find("## Relative to zag: zig"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("Wilcoxon"), std::string::npos) << md.output;
  EXPECT_EQ(bench({"report", d + "/results/t", "--reference", "nope"}, d + "/nope.log").code, 2);
  // bench summary rebuilds the same tables from the runs.
  const std::string before = readFile(d + "/results/t/summary.json");
  fs::remove(d + "/results/t/summary.json");
  const CliRun again = bench({"summary", d + "/results/t"}, d + "/summary.log");
  ASSERT_EQ(again.code, 0) << again.output;
  EXPECT_EQ(readFile(d + "/results/t/summary.json"), before);
  EXPECT_NE(again.output.find(cell), std::string::npos) << again.output;
}

// The local executor's core budget: threads: 0 is the machine's cores shared by the --jobs runs at
// once (cores / jobs each, so two run side by side), a run asking for every core runs alone; and
// the time and memory a run used are measured on its process tree (cpu_s, peak_rss_mb).
TEST(Runner, CoreBudgetAndResourcesAreMeasured) {
  const std::string d = scratchDir("runner-budget");
  const std::string gt = tinyDataset() + "/groundtruth.txt";
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  std::string pipes;
  for (const std::string name : {"share0", "share1", "all0", "all1"})
    pipes += "  - name: " + name + "\n    type: external\n    threads: " + (name[0] == 's' ? std::string("0") : std::to_string(cores)) +
             "\n    params: {command: 'date +%s.%N > $BENCH_OUT/start; echo $BENCH_THREADS > $BENCH_OUT/threads; sleep 1; cp " + gt +
             " $BENCH_TRAJECTORY; date +%s.%N > $BENCH_OUT/end'}\n";
  // Half a second of CPU and 200 MB written, in a grandchild (the shell's python; iter(f, False)
  // calls f until it returns False: a busy loop).
  pipes +=
      "  - name: heavy\n    type: external\n    threads: 1\n    params: {command: \"/usr/bin/python3 -c 'import time; b = bytearray(1) * (200 << 20); "
      "t = time.process_time(); [None for _ in iter(lambda: time.process_time() - t < 0.5, False)]' && cp " +
      gt + " $BENCH_TRAJECTORY\"}\n";
  const CliRun r = bench({"run", "--jobs", "2", writeConfig(d, config(d + "/results", pipes))}, d + "/log.txt");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/t/runs/tiny/";
  auto span = [&](const std::string& p) {
    return std::pair<double, double>(std::stod(readFile(runs + p + "/rep-0/start")), std::stod(readFile(runs + p + "/rep-0/end")));
  };
  auto overlap = [](std::pair<double, double> a, std::pair<double, double> b) { return a.first < b.second && b.first < a.second; };
  for (const char* p : {"share0", "share1"}) EXPECT_EQ(trim(readFile(runs + p + "/rep-0/threads")), std::to_string(std::max(1, cores / 2)));
  for (const char* p : {"all0", "all1"}) EXPECT_EQ(trim(readFile(runs + p + "/rep-0/threads")), std::to_string(cores));
  if (cores >= 2) {
    EXPECT_TRUE(overlap(span("share0"), span("share1"))) << "two half-machine runs side by side";
  }
  EXPECT_FALSE(overlap(span("all0"), span("all1"))) << "two all-core runs overlapped";
  for (const char* p : {"share0", "share1"}) EXPECT_FALSE(overlap(span(p), span("all0")) || overlap(span(p), span("all1"))) << p;
  const auto m = metrics(runs + "heavy/rep-0");
  ASSERT_EQ(m["status"], "ok") << m.dump(2);
  EXPECT_GE(m["timing"]["cpu_s"].get<double>(), 0.45);
  EXPECT_GE(m["timing"]["peak_rss_mb"].get<double>(), 200.0);
  EXPECT_LT(m["timing"]["peak_rss_mb"].get<double>(), 1000.0);
  // cpu_s is the run process's (the harness's loading and evaluation too): the busy half second shows on top.
  EXPECT_GE(m["timing"]["cpu_s"].get<double>(), metrics(runs + "all0/rep-0")["timing"]["cpu_s"].get<double>() + 0.4);
}

// An intrinsics override on images that carry their own intrinsics is an error, not half applied.
TEST(Runner, IntrinsicsOverrideOnPerImageIntrinsicsIsRefused) {
  const std::string d = scratchDir("runner-kover");
  fs::create_directories(d + "/set/images");
  fs::create_directories(d + "/set/gt_dense_cameras");
  const cv::Mat img(48, 64, CV_8UC1, cv::Scalar(90)), small(36, 48, CV_8UC1, cv::Scalar(90));
  const std::string cam = "100 0 32 0 100 24 0 0 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n";
  cv::imwrite(d + "/set/images/0000.png", img);
  cv::imwrite(d + "/set/images/0001.png", small);
  std::ofstream(d + "/set/gt_dense_cameras/0000.png.camera") << cam << "64 48\n";
  std::ofstream(d + "/set/gt_dense_cameras/0001.png.camera") << "75 0 24 0 75 18 0 0 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 0 0\n48 36\n";
  DatasetSpec s;
  s.name = "two";
  s.type = "strecha";
  s.path = d + "/set";
  EXPECT_TRUE(loadDataset(s).perFrameIntrinsics());
  s.intrinsics = std::array<double, 4>{100, 100, 32, 24};
  EXPECT_TRUE(throwsWith([&] { loadDataset(s); }, "1 of the 2 images have intrinsics of their own")) << "the override was accepted";
}

}  // namespace
}  // namespace bench
