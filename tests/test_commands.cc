// The small commands as a user calls them, each against figures computed here independently:
// bench c2m (every flag, the statistics it prints, the histogram), bench synth, bench model
// tin2poly and bench features-compare.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "src/io/mesh_io.h"
#include "src/io/ply.h"
#include "src/io/trajectory_io.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_layouts.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// numpy's default (linear) percentile of sorted values.
double percentile(const std::vector<double>& sorted, double p) {
  const double pos = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(pos), hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - static_cast<double>(lo));
}
double mean(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()); }
double populationStd(const std::vector<double>& v) {
  const double m = mean(v);
  double s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size()));
}

// A unit square in z = 0 (normal +z) and ten points above and below it at known distances.
struct C2mCase {
  std::string dir, mesh, cloud;
  std::vector<double> z = {-0.3, -0.09, -0.04, 0.0, 0.02, 0.07, 0.12, 0.26, 0.45, 0.8};
};
const C2mCase& c2mCase() {
  static const C2mCase c = [] {
    C2mCase c;
    c.dir = scratchDir("cmd-c2m");
    c.mesh = writeText(c.dir, "square.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
    PointCloud pc;
    for (std::size_t i = 0; i < c.z.size(); ++i) pc.points.emplace_back(0.1f + 0.08f * static_cast<float>(i), 0.5f, static_cast<float>(c.z[i]));
    c.cloud = c.dir + "/cloud.ply";
    writePly(c.cloud, pc);
    return c;
  }();
  return c;
}

nlohmann::json c2mJson(const std::vector<std::string>& extra, const std::string& name) {
  const C2mCase& c = c2mCase();
  std::vector<std::string> args = {"c2m", "--cloud", c.cloud, "--mesh", c.mesh, "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const CliRun r = bench(args, c.dir + "/" + name + ".log");
  EXPECT_EQ(r.code, 0) << r.output;
  return nlohmann::json::parse(r.output.substr(r.output.find('{')));
}

// bench itself links none of the pipelines' libraries (its dynamic section names no OpenCV, PCL,
// ViSP or Ceres' glog), runs its light commands itself and hands the others to bench-full beside it,
// which does link them; an unknown command and a delegated one answer as before.
TEST(LeanBench, LightCommandsHereTheOthersInBenchFull) {
  const std::string exe = BENCH_EXE, full = fs::path(exe).parent_path().string() + "/bench-full";
  const std::string lean_bytes = readFile(exe), full_bytes = readFile(full);
  for (const char* lib : {"libopencv_core", "libpcl_common", "libvisp_core", "libglog"}) {
    EXPECT_EQ(lean_bytes.find(lib), std::string::npos) << lib << " is linked into bench";
    EXPECT_NE(full_bytes.find(lib), std::string::npos) << lib << " is not linked into bench-full";
  }
  const std::string d = scratchDir("lean-bench");
  const CliRun help = bench({"eval", "--help"}, d + "/help.log");
  EXPECT_EQ(help.code, 0);
  EXPECT_NE(help.output.find("bench eval --gt FILE --est FILE"), std::string::npos) << help.output;
  const CliRun version = bench({"--version"}, d + "/version.log");  // handed over
  EXPECT_EQ(version.code, 0);
  EXPECT_NE(version.output.find("\nbench 0."), std::string::npos) << version.output;
  const CliRun unknown = bench({"frobnicate"}, d + "/unknown.log");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_NE(unknown.output.find("unknown command 'frobnicate'"), std::string::npos) << unknown.output;
  const CliRun synth = bench({"synth", "--help"}, d + "/synth.log");  // a bench-full command
  EXPECT_EQ(synth.code, 0) << synth.output;
}

// bench plans a matrix itself (#47): a copy of bench with no bench-full beside it checks a
// config, reads its datasets (image sizes from their headers), checks what each pipeline needs of
// them and prints the plan, as bench-full does; it lists the option tables (`bench params`); what
// needs the pipelines (a run, data to generate) it cannot do without bench-full, and says so.
TEST(LeanBench, PlansAMatrixAndListsTheOptionsWithoutBenchFull) {
  const std::string d = scratchDir("lean-alone");
  fs::create_directories(d + "/bin");
  fs::copy_file(BENCH_EXE, d + "/bin/bench");
  layouts::writeKitti(d + "/kitti", "00", 4);
  const std::string base = "name: t\noutput: " + d + "/results\ndatasets:\n  - name: k\n    type: kitti\n    path: " + d +
                           "/kitti/dataset/sequences/00\npipelines:\n  - name: sfm\n    type: sfm\n    params: {max_keypoints: 500}\n";
  const std::string cfg = writeText(d, "plan.yaml", base), full = fs::path(BENCH_EXE).parent_path().string() + "/bench-full";
  auto run = [&](const std::string& exe, const std::vector<std::string>& args, const std::string& name) {
    std::vector<std::string> argv = {exe};
    argv.insert(argv.end(), args.begin(), args.end());
    const int code = runCommand(argv, d + "/" + name + ".log");
    const std::string out = readFile(d + "/" + name + ".log");
    return CliRun{code, out.substr(out.find('\n') + 1)};  // after the "$ command" line
  };
  const CliRun alone = run(d + "/bin/bench", {"run", "--dry-run", cfg}, "alone");
  const CliRun reference = run(full, {"run", "--dry-run", cfg}, "full");
  ASSERT_EQ(alone.code, 0) << alone.output;
  EXPECT_NE(alone.output.find("# matrix: 1 dataset x 1 pipeline = 1 cell, 1 repeat: 1 run, 1 to run"), std::string::npos) << alone.output;
  // The same plan, to the letter.
  EXPECT_EQ(alone.output, reference.output);
  // What a pipeline needs of the data, checked from the data's files alone.
  const std::string rgbd = writeText(d, "rgbd.yaml", base + "  - name: rgbd\n    type: rgbd\n");
  const CliRun unmet = run(d + "/bin/bench", {"run", "--dry-run", rgbd}, "unmet");
  EXPECT_EQ(unmet.code, 2);
  EXPECT_NE(unmet.output.find("dataset 'k' / pipeline 'rgbd': dataset 'k' has no depth"), std::string::npos) << unmet.output;
  // A wrong option is an error naming the file, line and key, as ever.
  const std::string bad = writeText(d, "bad.yaml", base + "  - name: sfm2\n    type: sfm\n    params: {octaves: 0}\n");
  const CliRun wrong = run(d + "/bin/bench", {"run", "--dry-run", bad}, "wrong");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.output.find("bad.yaml:"), std::string::npos) << wrong.output;
  EXPECT_NE(wrong.output.find("octaves"), std::string::npos) << wrong.output;
  const CliRun params = run(d + "/bin/bench", {"params", "rgbd"}, "params");
  EXPECT_EQ(params.code, 0) << params.output;
  EXPECT_NE(params.output.find("depth_offset_x"), std::string::npos) << params.output;
  const CliRun real = run(d + "/bin/bench", {"run", cfg}, "real");
  EXPECT_EQ(real.code, 2);
  EXPECT_NE(real.output.find("cannot start " + d + "/bin/bench-full"), std::string::npos) << real.output;
}

// docs/params.md is what `bench params --markdown` prints from the option tables: editing an
// option without regenerating the docs fails here (bench params --markdown > docs/params.md).
TEST(ParamsCommand, TheDocsAreTheOptionTables) {
  const std::string d = scratchDir("params-cmd");
  const CliRun md = bench({"params", "--markdown"}, d + "/md.log");
  ASSERT_EQ(md.code, 0) << md.output;
  const std::string printed = md.output.substr(md.output.find('\n') + 1);  // after the "$ bench ..." line
  EXPECT_EQ(printed, readFile(std::string(BENCH_SOURCE_DIR) + "/docs/params.md"))
      << "docs/params.md is stale: bench params --markdown > docs/params.md";
  for (const char* block : {"sfm", "rgbd", "tracker", "colmap", "vsfm", "external", "dataset", "synthetic", "executor", "slurm", "evaluation"}) {
    const CliRun r = bench({"params", block}, d + "/" + block + ".log");
    EXPECT_EQ(r.code, 0) << block << ": " << r.output;
    EXPECT_GT(std::count(r.output.begin(), r.output.end(), '\n'), 0) << block;
  }
  const CliRun sfm = bench({"params", "sfm"}, d + "/sfm.log");
  EXPECT_NE(sfm.output.find("octaves"), std::string::npos) << sfm.output;
  EXPECT_NE(sfm.output.find("[1 .. 8]"), std::string::npos) << sfm.output;
  const CliRun unknown = bench({"params", "slam"}, d + "/unknown.log");
  EXPECT_NE(unknown.code, 0);
  EXPECT_NE(unknown.output.find("unknown pipeline type 'slam'"), std::string::npos) << unknown.output;
}

// Every command's --help is its section of docs/cli.md, compiled in: the page and the program
// say the same (a section with a {name} is filled in from the program's tables).
TEST(HelpCommand, EveryCommandsHelpIsItsSectionOfTheDocs) {
  const std::string d = scratchDir("help-cmd");
  const std::string md = readFile(std::string(BENCH_SOURCE_DIR) + "/docs/cli.md");
  int sections = 0;
  for (std::size_t at = md.find("\n## `bench "); at != std::string::npos; at = md.find("\n## `bench ", at + 1)) ++sections;
  const std::vector<std::string> commands = {"run",  "collect",          "eval",   "synth", "summary", "report", "compare", "c2m", "model",
                                             "data", "features-compare", "params", "db",    "history", "bisect"};
  EXPECT_EQ(sections, static_cast<int>(commands.size()));
  for (const std::string& c : commands) {
    const CliRun r = bench({c, "--help"}, d + "/" + c + ".log");
    EXPECT_EQ(r.code, 0) << c << ": " << r.output;
    const std::string printed = r.output.substr(r.output.find('\n') + 1);  // after the "$ bench ..." line
    EXPECT_EQ(printed.rfind("bench " + c, 0), 0u) << c << ": " << printed;
    const std::size_t at = md.find("## `bench " + c + "`\n");
    ASSERT_NE(at, std::string::npos) << c << " has no section in docs/cli.md";
    const std::size_t begin = md.find("```text\n", at) + 8;
    const std::string block = md.substr(begin, md.find("\n```", begin) - begin + 1);
    if (block.find('{') == std::string::npos || c == "model") {
      EXPECT_EQ(printed, block) << c;
    } else {
      EXPECT_EQ(printed.substr(0, block.find('{')), block.substr(0, block.find('{'))) << c;
      EXPECT_EQ(printed.find("{eval_flags}"), std::string::npos);
    }
  }
  EXPECT_NE(bench({"params", "--help"}, d + "/p.log").output.find("sfm"), std::string::npos);  // {pipeline_types} filled in
}

TEST(C2mCommand, StatisticsOfKnownDistances) {
  const C2mCase& c = c2mCase();
  const nlohmann::json j = c2mJson({}, "plain");
  std::vector<double> a;
  for (double z : c.z) a.push_back(std::abs(static_cast<double>(static_cast<float>(z))));
  std::sort(a.begin(), a.end());
  const double tol = 1e-6;  // the cloud is stored as float
  EXPECT_EQ(j["points"], 10);
  EXPECT_EQ(j["measured"], 10);
  EXPECT_TRUE(j["signed"].get<bool>());
  EXPECT_NEAR(j["mean_signed_m"].get<double>(), mean(c.z), tol);
  EXPECT_NEAR(j["mean_abs_m"].get<double>(), mean(a), tol);
  EXPECT_NEAR(j["median_abs_m"].get<double>(), percentile(a, 50), tol);
  EXPECT_NEAR(j["std_abs_m"].get<double>(), populationStd(a), tol);
  EXPECT_NEAR(j["max_abs_m"].get<double>(), 0.8, tol);
  for (const auto& [key, p] : std::vector<std::pair<const char*, double>>{{"p90_m", 90}, {"p95_m", 95}, {"p99_m", 99}})
    EXPECT_NEAR(j[key].get<double>(), percentile(a, p), tol) << key;
  double sq = 0;
  for (double x : a) sq += x * x;
  EXPECT_NEAR(j["rmse_m"].get<double>(), std::sqrt(sq / 10), tol);
  // The default thresholds 0.1, 0.2, 0.5, 1 m: share of all points, mean and std of those within.
  const std::vector<double> thresholds = {0.1, 0.2, 0.5, 1.0};
  ASSERT_EQ(j["within"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    std::vector<double> in;
    for (double x : a)
      if (x <= thresholds[k]) in.push_back(x);
    const auto& w = j["within"][k];
    EXPECT_EQ(w["max_distance_m"].get<double>(), thresholds[k]);
    EXPECT_EQ(w["count"].get<std::size_t>(), in.size()) << thresholds[k];
    EXPECT_NEAR(w["share"].get<double>(), static_cast<double>(in.size()) / 10, 1e-12);
    EXPECT_NEAR(w["mean_m"].get<double>(), mean(in), tol);
    EXPECT_NEAR(w["std_m"].get<double>(), populationStd(in), tol);
  }
  // Histogram of |d|: 50 equal bins from 0 to the largest, the largest in the last bin.
  const auto& edges = j["histogram"]["edges_m"];
  const auto& counts = j["histogram"]["counts"];
  ASSERT_EQ(edges.size(), 51u);
  ASSERT_EQ(counts.size(), 50u);
  EXPECT_EQ(edges[0].get<double>(), 0.0);
  EXPECT_NEAR(edges[50].get<double>(), 0.8, tol);
  const double w = a.back() / 50;  // the largest |d|, as stored (float)
  for (std::size_t b = 0; b < 50; ++b) {
    EXPECT_NEAR(edges[b].get<double>(), w * static_cast<double>(b), tol);
    std::size_t n = 0;
    for (double x : a) n += x >= w * static_cast<double>(b) - 1e-9 && (x < w * static_cast<double>(b + 1) - 1e-9 || (b == 49 && x <= a.back()));
    EXPECT_EQ(counts[b].get<std::size_t>(), n) << "bin " << b;
  }
  // The text output: the same figures.
  const CliRun text = bench({"c2m", "--cloud", c.cloud, "--mesh", c.mesh}, c.dir + "/text.log");
  ASSERT_EQ(text.code, 0);
  char line[160];
  std::snprintf(line, sizeof line, "|d|: mean %.4f, median %.4f, rmse %.4f, p95 %.4f, max %.4f m; signed mean %.4f m", mean(a), percentile(a, 50),
                std::sqrt(sq / 10), percentile(a, 95), 0.8, mean(c.z));
  EXPECT_NE(text.output.find(line), std::string::npos) << line << "\n" << text.output;
}

TEST(C2mCommand, UnsignedMaxDistThresholdsAndOutputs) {
  const C2mCase& c = c2mCase();
  const nlohmann::json j =
      c2mJson({"--unsigned", "--max-dist", "0.5", "--thresholds", "0.05,0.15", "--out", c.dir + "/d.ply", "--colored", c.dir + "/c.ply"}, "flags");
  EXPECT_FALSE(j["signed"].get<bool>());
  EXPECT_EQ(j["measured"], 9);  // 0.8 m is beyond the cap
  EXPECT_EQ(j["invalid"], 1);
  std::vector<double> a;
  for (double z : c.z)
    if (std::abs(z) <= 0.5) a.push_back(std::abs(z));
  EXPECT_NEAR(j["mean_signed_m"].get<double>(), mean(a), 1e-6) << "unsigned: the signed mean is the mean distance";
  EXPECT_NEAR(j["max_abs_m"].get<double>(), 0.45, 1e-6);
  ASSERT_EQ(j["within"].size(), 2u);
  EXPECT_EQ(j["within"][0]["count"], 3);  // 0, 0.02, 0.04
  EXPECT_EQ(j["within"][1]["count"], 6);  // and 0.07, 0.09, 0.12
  EXPECT_NEAR(j["within"][1]["share"].get<double>(), 0.6, 1e-12);
  // --out: the cloud with a C2M_distance field (the unsigned distances; NaN beyond the cap);
  // --colored: one colour per point.
  const PointCloud out = readPlyCloud(c.dir + "/d.ply");
  ASSERT_EQ(out.size(), 10u);
  const auto field = std::find_if(out.scalars.begin(), out.scalars.end(), [](const auto& s) { return s.first == "C2M_distance"; });
  ASSERT_NE(field, out.scalars.end());
  for (std::size_t i = 0; i < 10; ++i) {
    if (std::abs(c.z[i]) > 0.5)
      EXPECT_FALSE(std::isfinite(field->second[i])) << i;
    else
      EXPECT_NEAR(field->second[i], std::abs(c.z[i]), 1e-6) << i;
  }
  const PointCloud colored = readPlyCloud(c.dir + "/c.ply");
  ASSERT_EQ(colored.size(), 10u);
  EXPECT_EQ(colored.colors.size(), 10u);
  EXPECT_NE(colored.colors[0], colored.colors[4]) << "0.3 m and 0 m get different colours";
  // Signed, the points below the square are negative in the field.
  c2mJson({"--out", c.dir + "/s.ply"}, "signed-out");
  const PointCloud s = readPlyCloud(c.dir + "/s.ply");
  const auto sf = std::find_if(s.scalars.begin(), s.scalars.end(), [](const auto& x) { return x.first == "C2M_distance"; });
  ASSERT_NE(sf, s.scalars.end());
  EXPECT_NEAR(sf->second[0], -0.3, 1e-6);
  EXPECT_NEAR(sf->second[9], 0.8, 1e-6);
  // Bad flags are errors naming the flag.
  const CliRun bad = bench({"c2m", "--cloud", c.cloud, "--mesh", c.mesh, "--thresholds", "0.1,abc"}, c.dir + "/bad.log");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.output.find("thresholds"), std::string::npos) << bad.output;
}

TEST(SynthCommand, WritesWhatItWasAskedFor) {
  const std::string d = scratchDir("cmd-synth");
  const CliRun r = bench({"synth", d + "/a", "--frames", "5", "--width", "64", "--height", "48", "--focal", "320", "--seed", "3"}, d + "/a.log");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"rgb.txt", "depth.txt", "groundtruth.txt", "intrinsics.txt", "mesh.ply", "doors.cao", "synthetic.json"})
    EXPECT_TRUE(fs::exists(d + "/a/" + f)) << f;
  EXPECT_EQ(readTrajectory(d + "/a/groundtruth.txt").size(), 5u);
  // fx = focal x width / 640, the principal point at the centre.
  const auto k = readLines(d + "/a/intrinsics.txt", "intrinsics", false, false);
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(splitFields(k[0].second), (std::vector<std::string>{"32.000000", "32.000000", "31.500000", "23.500000"}));
  std::size_t images = 0;
  for (const auto& e : fs::directory_iterator(d + "/a/rgb")) {
    const cv::Mat img = cv::imread(e.path().string(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(img.cols, 64);
    EXPECT_EQ(img.rows, 48);
    ++images;
  }
  EXPECT_EQ(images, 5u);
  for (const auto& e : fs::directory_iterator(d + "/a/depth")) EXPECT_EQ(cv::imread(e.path().string(), cv::IMREAD_UNCHANGED).type(), CV_16UC1);
  // Deterministic for a seed; another seed, another texture.
  ASSERT_EQ(bench({"synth", d + "/b", "--frames", "5", "--width", "64", "--height", "48", "--focal", "320", "--seed", "3"}, d + "/b.log").code, 0);
  ASSERT_EQ(bench({"synth", d + "/c", "--frames", "5", "--width", "64", "--height", "48", "--focal", "320", "--seed", "4"}, d + "/c.log").code, 0);
  const std::string first = fs::directory_iterator(d + "/a/rgb")->path().filename().string();
  EXPECT_EQ(readFile(d + "/a/rgb/" + first), readFile(d + "/b/rgb/" + first));
  EXPECT_NE(readFile(d + "/a/rgb/" + first), readFile(d + "/c/rgb/" + first));
  EXPECT_EQ(readFile(d + "/a/groundtruth.txt"), readFile(d + "/b/groundtruth.txt"));
}

TEST(ModelCommand, Tin2polyMergesCoplanarTrianglesWithinTheAngle) {
  const std::string d = scratchDir("cmd-tin2poly");
  // A cube of 12 triangles, and a sheet folded by 0.5 degrees along its middle (4 triangles).
  TriangleMesh cube;
  for (int i = 0; i < 8; ++i) cube.vertices.emplace_back(i & 1, (i >> 1) & 1, (i >> 2) & 1);
  cube.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                    {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  writePly(d + "/cube.ply", cube);
  ASSERT_EQ(bench({"model", "tin2poly", d + "/cube.ply", d + "/cube.cao"}, d + "/cube.log").code, 0);
  const PolygonModel c = readCao(d + "/cube.cao");
  EXPECT_EQ(c.faces.size(), 6u);
  for (const auto& f : c.faces) EXPECT_EQ(f.vertices.size(), 4u);
  EXPECT_EQ(c.vertices.size(), 8u);
  TriangleMesh sheet;
  const double h = std::tan(0.5 * M_PI / 180);
  sheet.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 0, h}, {2, 1, h}};
  sheet.triangles = {{0, 1, 2}, {1, 3, 2}, {1, 4, 3}, {4, 5, 3}};
  writePly(d + "/sheet.ply", sheet);
  ASSERT_EQ(bench({"model", "tin2poly", d + "/sheet.ply", d + "/one.cao"}, d + "/one.log").code, 0);  // default 1 degree
  EXPECT_EQ(readCao(d + "/one.cao").faces.size(), 1u);
  ASSERT_EQ(bench({"model", "tin2poly", d + "/sheet.ply", d + "/two.cao", "--angle", "0.2"}, d + "/two.log").code, 0);
  EXPECT_EQ(readCao(d + "/two.cao").faces.size(), 2u);
  ASSERT_EQ(bench({"model", "tin2poly", d + "/cube.ply", d + "/cube.wrl"}, d + "/wrl.log").code, 0);
  EXPECT_EQ(readMesh(d + "/cube.wrl").triangles.size(), 12u) << "the VRML faces triangulate back to the cube";
}

TEST(FeaturesCommand, ComparesSurfAndSiftOnPairs) {
  const std::string d = scratchDir("cmd-features");
  ASSERT_EQ(bench({"synth", d + "/data", "--frames", "4", "--width", "320", "--height", "240"}, d + "/synth.log").code, 0);
  const CliRun r = bench({"features-compare", "--type", "tum", "--path", d + "/data", "--pairs", "2"}, d + "/f.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("2 pairs (i, i + 1)"), std::string::npos) << r.output;
  const char* detectors[2] = {"surf (ours)", "sift (opencv)"};
  // A detector's row of the pairs table: frames, keypoints per image, matches, verified matches.
  auto row = [](const std::string& out, const std::string& name) {
    std::vector<double> v;
    const auto at = out.find(name);
    if (at == std::string::npos) return v;
    for (const std::string& f : splitFields(out.substr(at + name.size(), out.find('\n', at) - at - name.size()))) v.push_back(std::stod(f));
    return v;
  };
  double v[2][4] = {};
  for (int k = 0; k < 2; ++k) {
    const std::string name = detectors[k];
    const std::vector<double> f = row(r.output, name);
    ASSERT_EQ(f.size(), 4u) << r.output;
    for (int i = 0; i < 4; ++i) v[k][i] = f[static_cast<std::size_t>(i)];
    EXPECT_GT(v[k][1], 100) << name << ": keypoints per image";
    EXPECT_GT(v[k][3], 10) << name << ": verified matches per pair";
    EXPECT_LE(v[k][3], v[k][2]) << name << ": verified are a subset of the matches";
  }
  char ratio[96];
  std::snprintf(ratio, sizeof ratio, "verified matches %.2f", v[0][3] / v[1][3]);
  // The ratio is of the unrounded means: within the rounding of the printed counts.
  const auto at = r.output.find("verified matches ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_NEAR(std::stod(r.output.substr(at + 17)), v[0][3] / v[1][3], 0.03) << ratio << "\n" << r.output;
  // The synthetic data has depth and poses: each detector's matches against the truth. A wrong
  // pose convention or depth lookup would put nearly every match pixels away.
  const auto truth = r.output.find("ratio-test matches against the ground truth");
  ASSERT_NE(truth, std::string::npos) << r.output;
  for (const std::string name : {"surf (ours)", "sift (opencv)"}) {
    const auto line = r.output.find(name, truth);
    ASSERT_NE(line, std::string::npos) << r.output;
    const std::string l = r.output.substr(line, r.output.find('\n', line) - line);
    const std::size_t checked = std::stoul(l.substr(name.size()));
    const std::size_t within = std::stoul(l.substr(l.find("within 3 px") + 11));
    const double median = std::stod(l.substr(l.find("median") + 6));
    EXPECT_GT(within, checked / 2) << l;
    EXPECT_LT(median, 1.0) << l;
  }
  // --sift-keep largest: the cap keeps OpenCV's largest keypoints (COLMAP's choice), so fewer of its
  // matches are of the smallest scales than with the strongest; anything else is refused.
  auto smallest = [](const std::string& out) {  // sift's matches below sigma 2
    const auto at = out.find("sigma < 2", out.find("sift (opencv)", out.find("ratio-test matches against the ground truth")));
    if (at == std::string::npos) return -1L;
    const std::string count = splitFields(out.substr(at + 9, out.find('\n', at) - at - 9)).front();
    return count.empty() || count[0] == '-' ? 0L : std::stol(count);  // "-": none
  };
  const CliRun strongest =
      bench({"features-compare", "--type", "tum", "--path", d + "/data", "--pairs", "2", "--max-keypoints", "150"}, d + "/fs.log");
  const CliRun largest =
      bench({"features-compare", "--type", "tum", "--path", d + "/data", "--pairs", "2", "--max-keypoints", "150", "--sift-keep", "largest"},
            d + "/fl.log");
  ASSERT_EQ(largest.code, 0) << largest.output;
  EXPECT_NE(largest.output.find("sift (opencv)"), std::string::npos);
  EXPECT_GE(smallest(strongest.output), 0) << strongest.output;
  EXPECT_LT(smallest(largest.output), smallest(strongest.output)) << largest.output << strongest.output;
  // --gap: pairs (i, i + 2), a wider baseline: fewer of each detector's matches verified than
  // between consecutive images; a gap the dataset cannot hold is refused.
  const CliRun wide = bench({"features-compare", "--type", "tum", "--path", d + "/data", "--pairs", "2", "--gap", "2"}, d + "/fg.log");
  ASSERT_EQ(wide.code, 0) << wide.output;
  EXPECT_NE(wide.output.find("2 pairs (i, i + 2)"), std::string::npos) << wide.output;
  for (int k = 0; k < 2; ++k) {
    const std::vector<double> f = row(wide.output, detectors[k]);
    ASSERT_EQ(f.size(), 4u) << wide.output;
    EXPECT_LT(f[3], v[k][3]) << detectors[k] << ": verified matches per pair, gap 2 against gap 1\n" << wide.output;
  }
  const CliRun too_wide = bench({"features-compare", "--type", "tum", "--path", d + "/data", "--gap", "4"}, d + "/fw.log");
  EXPECT_NE(too_wide.code, 0);
  EXPECT_NE(too_wide.output.find("--gap 4: the dataset has 4 images"), std::string::npos) << too_wide.output;
  // --patch-refine: SURF's matches aligned by their pixels lie nearer the truth than as detected.
  const CliRun patch = bench({"features-compare", "--type", "tum", "--path", d + "/data", "--pairs", "2", "--patch-refine"}, d + "/fp.log");
  ASSERT_EQ(patch.code, 0) << patch.output;
  const auto aligned = patch.output.find("surf matches aligned by their pixels (");
  ASSERT_NE(aligned, std::string::npos) << patch.output;
  EXPECT_GT(std::stoul(patch.output.substr(aligned + 38)), 20u) << patch.output;
  const auto before = patch.output.find("median ", aligned), after = patch.output.find("median ", patch.output.find("\nafter", aligned));
  ASSERT_NE(after, std::string::npos) << patch.output;
  EXPECT_LT(std::stod(patch.output.substr(after + 7)), 0.8 * std::stod(patch.output.substr(before + 7))) << patch.output;
  EXPECT_NE(patch.output.find("not aligned: outside "), std::string::npos) << patch.output;
  const CliRun bad = bench({"features-compare", "--type", "tum", "--path", d + "/data", "--sift-keep", "best"}, d + "/fb.log");
  EXPECT_NE(bad.code, 0);
  EXPECT_NE(bad.output.find("--sift-keep: strongest or largest"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace bench
