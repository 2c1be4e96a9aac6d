// Perturbation sweeps: the levels and names, each perturbation measured on the loaded corridor
// (deterministic, the source folder untouched), the config's expansion with errors on their line,
// where a pipeline breaks, a sweep x perturbation matrix through bench run with its report, HTML
// and figures, and the dry run's matrix size and time estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include <filesystem>
#include <opencv2/imgproc.hpp>

#include "datasets/images.h"
#include "datasets/perturbation.h"
#include "src/config/config.h"
#include "src/report/report_model.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> namesOf(const std::vector<nlohmann::json>& levels) {
  std::vector<std::string> n;
  for (const auto& l : levels) n.push_back(perturbationName("c", l));
  return n;
}

TEST(Perturb, EachAxisAloneWithTheCleanCopyOnceOrEveryCombination) {
  const auto axes = nlohmann::json::parse(R"({"image_noise": [0, 2, 5], "blur": [0, 1.5]})");
  const auto each = perturbationLevels(axes, false);
  EXPECT_EQ(namesOf(each), (std::vector<std::string>{"c", "c[blur=1.5]", "c[image_noise=2]", "c[image_noise=5]"}));
  EXPECT_EQ(each[3], nlohmann::json::parse(R"({"blur": 0, "image_noise": 5})"));  // every axis of the family, with its level
  const auto grid = perturbationLevels(axes, true);
  ASSERT_EQ(grid.size(), 6u);
  EXPECT_EQ(perturbationName("c", grid[5]), "c[blur=1.5,image_noise=5]");
  // Without its identity level an axis gives no clean copy; resolution's identity is 1.
  EXPECT_EQ(namesOf(perturbationLevels(nlohmann::json::parse(R"({"resolution": [1.0, 0.5]})"), false)),
            (std::vector<std::string>{"c", "c[resolution=0.5]"}));
  EXPECT_EQ(namesOf(perturbationLevels(nlohmann::json::parse(R"({"drop_frames": [0.1, 0.3]})"), false)),
            (std::vector<std::string>{"c[drop_frames=0.1]", "c[drop_frames=0.3]"}));
  const auto err = [](const char* axes) {
    try {
      perturbationLevels(nlohmann::json::parse(axes), false);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(err(R"({"fog": [1]})").find("fog: unknown perturbation (image_noise, blur"), std::string::npos);
  EXPECT_NE(err(R"({"blur": [-1]})").find("blur: level -1 is outside [0, 50]"), std::string::npos);
  EXPECT_NE(err(R"({"brightness": [0]})").find("brightness: level 0 is outside (0, 10]"), std::string::npos);
  EXPECT_NE(err(R"({"resolution": [2]})").find("resolution: level 2 is outside"), std::string::npos);
  EXPECT_NE(err(R"({"drop_frames": [0.1, 0.1]})").find("listed twice"), std::string::npos);
  EXPECT_NE(err(R"({"blur": ["a"]})").find("levels must be numbers"), std::string::npos);
  EXPECT_NE(err(R"({"blur": []})").find("non-empty list"), std::string::npos);
}

TEST(Perturb, TheDocsListEveryAxisAsTheTableDeclaresIt) {
  const std::string doc = readFile(std::string(BENCH_SOURCE_DIR) + "/docs/experiments.md");
  for (const PerturbAxis& a : perturbAxes()) {
    char row[400];
    std::snprintf(row, sizeof row, "| `%s` | %g | %s%g, %g] | %s |", a.name, a.identity, a.lo_open ? "(" : "[", a.lo, a.hi, a.what);
    EXPECT_NE(doc.find(row), std::string::npos) << row;
  }
}

DatasetSpec corridorSpec(const std::string& dir) { return folderSpec("tum", dir, "c"); }

double stddev(const cv::Mat& m) {
  cv::Scalar mean, sd;
  cv::meanStdDev(m, mean, sd);
  return sd[0];
}

TEST(Perturb, EachPerturbationDoesWhatItSaysOnLoadDeterministically) {
  const std::string dir = generatedCorridorFolder("perturb-load", 20, 320, 240);
  const DatasetSpec clean_spec = corridorSpec(dir);
  const Dataset clean = loadDataset(clean_spec);
  auto with = [&](const char* axis, double level, unsigned seed = 7) {
    DatasetSpec s = clean_spec;
    EXPECT_EQ(s.perturb.set(axis, level), "");
    s.perturb.seed = seed;
    return loadDataset(s);
  };
  // Image noise: the added field has the sigma asked for, is the same each time it is loaded,
  // the same on the grey and the colour image, another for another frame or seed.
  const Dataset noisy = with("image_noise", 6);
  cv::Mat g0, g1, diff;
  loadGray(clean, 3).convertTo(g0, CV_32F);
  loadGray(noisy, 3).convertTo(g1, CV_32F);
  diff = g1 - g0;
  EXPECT_NEAR(stddev(diff), 6.0, 0.35);
  EXPECT_EQ(cv::norm(loadGray(noisy, 3), loadGray(noisy, 3), cv::NORM_INF), 0.0);
  cv::Mat from_colour;
  cv::cvtColor(loadImage(noisy, 3), from_colour, cv::COLOR_BGR2GRAY);
  cv::Mat clean_colour_grey;
  cv::cvtColor(loadImage(clean, 3), clean_colour_grey, cv::COLOR_BGR2GRAY);
  cv::Mat a, b;
  from_colour.convertTo(a, CV_32F);
  clean_colour_grey.convertTo(b, CV_32F);
  cv::Mat colour_noise = a - b;
  cv::Mat corr;
  cv::matchTemplate(colour_noise, diff, corr, cv::TM_CCOEFF_NORMED);
  EXPECT_GT(corr.at<float>(0, 0), 0.95) << "the colour image carries the grey image's noise field";
  EXPECT_GT(cv::norm(loadGray(noisy, 3), loadGray(noisy, 4), cv::NORM_L1), 0.0);
  EXPECT_GT(cv::norm(loadGray(noisy, 3), loadGray(with("image_noise", 6, 8), 3), cv::NORM_INF), 0.0);
  // Blur: the Laplacian's energy drops; brightness: the mean halves.
  cv::Mat lap0, lap1;
  cv::Laplacian(loadGray(clean, 3), lap0, CV_32F);
  cv::Laplacian(loadGray(with("blur", 2), 3), lap1, CV_32F);
  EXPECT_LT(stddev(lap1), 0.5 * stddev(lap0));
  EXPECT_NEAR(cv::mean(loadGray(with("brightness", 0.5), 3))[0], 0.5 * cv::mean(loadGray(clean, 3))[0], 1.0);
  // Depth noise: (z' - z) / z^2 has the sigma asked for; no reading stays no reading.
  const cv::Mat z0 = loadDepth(clean, 3), z1 = loadDepth(with("depth_noise", 0.01), 3);
  std::vector<double> e;
  for (int y = 0; y < z0.rows; ++y)
    for (int x = 0; x < z0.cols; ++x) {
      const float u = z0.at<float>(y, x), v = z1.at<float>(y, x);
      if (u == 0)
        EXPECT_EQ(v, 0.0f);
      else
        e.push_back((v - u) / (u * u));
    }
  ASSERT_GT(e.size(), 1000u);
  EXPECT_NEAR(stddev(cv::Mat(e)), 0.01, 0.001);
  // Resolution: K, images and depth at half size.
  const Dataset half = with("resolution", 0.5);
  EXPECT_EQ(half.K.width, clean.K.width / 2);
  EXPECT_DOUBLE_EQ(half.K.fx, clean.K.fx / 2);
  EXPECT_EQ(loadGray(half, 0).cols, clean.K.width / 2);
  EXPECT_EQ(loadDepth(half, 0).rows, clean.K.height / 2);
  // Dropped frames: 30 % fewer, the kept keep their stamps and ground truth; by seed.
  const Dataset dropped = with("drop_frames", 0.3);
  ASSERT_EQ(dropped.frames.size(), 14u);
  std::size_t j = 0;
  for (const Frame& f : dropped.frames) {
    while (j < clean.frames.size() && clean.frames[j].id != f.id) ++j;
    ASSERT_LT(j, clean.frames.size());
    EXPECT_EQ(f.stamp, clean.frames[j].stamp);
    EXPECT_TRUE(f.gt && clean.frames[j].gt && *f.gt == *clean.frames[j].gt);
  }
  std::vector<std::size_t> ids, again, other;
  for (const Frame& f : dropped.frames) ids.push_back(f.id);
  for (const Frame& f : with("drop_frames", 0.3).frames) again.push_back(f.id);
  for (const Frame& f : with("drop_frames", 0.3, 99).frames) other.push_back(f.id);
  EXPECT_EQ(ids, again);
  EXPECT_NE(ids, other);
  // Programs that read the files get converted copies of a perturbed dataset.
  EXPECT_FALSE(clean.filesNeedConversion());
  EXPECT_TRUE(noisy.filesNeedConversion());
  EXPECT_TRUE(half.filesNeedConversion() && half.depthNeedsConversion());
  EXPECT_TRUE(with("depth_noise", 0.01).depthNeedsConversion());
}

TEST(Perturb, ConfigExpandsTheDatasetAndNamesErrorsByLine) {
  const std::string d = scratchDir("perturb-config");
  const std::string data = generatedCorridorFolder("perturb-config-data", 4, 64, 48);
  const std::string head = "name: t\noutput: " + d + "/results\nseed: 5\ndatasets:\n  - name: c\n    type: tum\n    path: " + data + "\n";
  const RunConfig c = parseConfig(head +
                                      "    perturb: {image_noise: [0, 2, 5], drop_frames: [0.2]}\n"
                                      "pipelines:\n  - name: sfm\n    type: sfm\n    only: [c]\n",
                                  "c.yaml");
  ASSERT_EQ(c.datasets.size(), 4u);
  EXPECT_EQ(c.datasets[0].name, "c[drop_frames=0.2]");
  EXPECT_EQ(c.datasets[1].name, "c");
  EXPECT_EQ(c.datasets[3].name, "c[image_noise=5]");
  EXPECT_EQ(c.datasets[3].perturb.image_noise, 5);
  EXPECT_EQ(c.datasets[3].perturb.seed, 5u);  // the config's seed
  EXPECT_EQ(c.datasets[3].perturb_base, "c");
  EXPECT_EQ(DatasetSpec::fromJson(c.datasets[3].toJson()).perturb.toJson(), c.datasets[3].perturb.toJson());
  EXPECT_EQ(c.pipelines[0].only.size(), 4u);  // the entry's name stands for all its copies
  // The clean copy has the identity of the same dataset without perturb: its runs stay.
  const RunConfig plain = parseConfig(head + "pipelines:\n  - name: sfm\n    type: sfm\n", "c.yaml");
  EXPECT_EQ(c.datasets[1].identityJson(), plain.datasets[0].identityJson());
  const auto bad = [&](const std::string& lines) {
    return errorOf([&] { parseConfig(head + lines + "pipelines:\n  - name: sfm\n    type: sfm\n", "c.yaml"); });
  };
  std::string e = bad("    perturb:\n      blur: [0, 1]\n      fog: [1, 2]\n");
  EXPECT_NE(e.find("c.yaml:10"), std::string::npos) << e;
  EXPECT_NE(e.find("fog: unknown perturbation"), std::string::npos) << e;
  e = bad("    perturb:\n      blur: [0, 100]\n");
  EXPECT_NE(e.find("c.yaml:9"), std::string::npos) << e;
  EXPECT_NE(e.find("level 100 is outside"), std::string::npos) << e;
  e = bad("    perturb_mode: all\n    perturb: {blur: [1]}\n");
  EXPECT_NE(e.find("perturb_mode"), std::string::npos) << e;
  e = bad("    perturb_mode: grid\n");
  EXPECT_NE(e.find("goes with perturb"), std::string::npos) << e;
}

// A summary with one family: levels 0, 2, 5 of image_noise; "a" registers less and less, "b"
// fails at 5.
nlohmann::json familySummary() {
  nlohmann::json s = {{"datasets", {"c", "c[image_noise=2]", "c[image_noise=5]"}}, {"pipelines", {"a", "b"}}, {"rows", nlohmann::json::array()}};
  const double reg_a[] = {1.0, 0.9, 0.5};
  for (int i = 0; i < 3; ++i)
    for (const std::string p : {"a", "b"}) {
      const std::string d = s["datasets"][i];
      nlohmann::json row = {{"dataset", d},
                            {"pipeline", p},
                            {"runs", 2},
                            {"ok", 2},
                            {"perturbation",
                             {{"base", "c"},
                              {"levels",
                               {{"image_noise", i == 0   ? 0
                                                : i == 1 ? 2
                                                         : 5}}}}}};
      const double reg = p == "a" ? reg_a[i] : 1.0;
      row["metrics"] = {{"ate_rmse", {{"mean", 0.01 * (i + 1)}, {"std", 0.001}, {"n", 2}, {"values", {0.01 * (i + 1), 0.01 * (i + 1)}}}},
                        {"registered", {{"mean", reg}, {"std", 0}, {"n", 2}, {"values", {reg, reg}}}}};
      if (p == "b" && i == 2) {
        row["ok"] = 0;
        row["metrics"] = nlohmann::json::object();
        row["failures"] = {{{"repeat", 0}, {"error", "lost"}}, {{"repeat", 1}, {"error", "lost"}}};
      }
      s["rows"].push_back(row);
    }
  return s;
}

TEST(Perturb, APipelineBreaksAtTheFirstLevelThatFailsOrRegistersTooLittle) {
  const ReportModel m = buildReport(familySummary());
  ASSERT_EQ(m.robustness.size(), 1u);
  ASSERT_EQ(m.robustness[0].curves.size(), 1u);
  const RobustnessCurve& c = m.robustness[0].curves[0];
  EXPECT_EQ(c.levels, (std::vector<double>{0, 2, 5}));
  EXPECT_EQ(c.breaks, (std::vector<int>{2, 2}));  // a: registered 0.5 < 0.8; b: failed
  EXPECT_NE(c.why[0].find("registered 0.5 < 0.8"), std::string::npos) << c.why[0];
  EXPECT_EQ(c.why[1], "failed");
  ModelOptions strict_options;
  strict_options.break_fraction = 0.95;
  const ReportModel strict = buildReport(familySummary(), strict_options);
  EXPECT_EQ(strict.robustness[0].curves[0].breaks[0], 1);  // 0.9 < 0.95
}

TEST(Perturb, SweepTimesPerturbationRunsWithItsReportFiguresAndDryRunEstimate) {
  const std::string d = scratchDir("perturb-run");
  const std::string data = generatedCorridorFolder("perturb-run-data", 16, 320, 240);
  // The source folder is never written: every file's content before and after.
  auto folderHash = [&] {
    std::string all;
    for (const auto& e : fs::recursive_directory_iterator(data))
      if (e.is_regular_file()) all += e.path().string() + hashText(readFile(e.path().string()));
    return hashText(all);
  };
  const std::string before = folderHash();
  const std::string config = "name: t\noutput: " + d +
                             "/results\ntimeout: 600\nexecutor: {jobs: 2}\ndatasets:\n  - name: corridor\n    type: tum\n    path: " + data +
                             "\n    perturb: {image_noise: [0, 4, 12], drop_frames: [0.25]}\npipelines:\n"
                             "  - name: rgbd\n    type: rgbd\n    sweep: {max_keypoints: [300, 1500], ratio: [0.6, 0.7, 0.8]}\n";
  const std::string cfg = writeText(d, "run.yaml", config);
  const CliRun dry = bench({"run", "--dry-run", cfg}, d + "/dry.log");
  ASSERT_EQ(dry.code, 0) << dry.output;
  EXPECT_NE(dry.output.find("# matrix: 4 datasets x 6 pipelines = 24 cells, 1 repeat: 24 runs, 24 to run"), std::string::npos) << dry.output;
  EXPECT_NE(dry.output.find("estimated time: unknown"), std::string::npos) << dry.output;

  const CliRun r = bench({"run", "--quiet", cfg}, d + "/run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(folderHash(), before);
  const auto m = metrics(d + "/results/t/runs/corridor[image_noise=12]/rgbd[max_keypoints=1500,ratio=0.7]/rep-0");
  EXPECT_EQ(m["perturbation"]["base"], "corridor");
  EXPECT_EQ(m["perturbation"]["levels"]["image_noise"], 12);
  const auto dropped = metrics(d + "/results/t/runs/corridor[drop_frames=0.25]/rgbd[max_keypoints=1500,ratio=0.7]/rep-0");
  EXPECT_EQ(dropped["eval"]["registered"]["expected_frames"], 12) << dropped["eval"]["registered"].dump();

  const CliRun js = bench({"report", d + "/results/t", "--format", "json"}, d + "/report.log");
  ASSERT_EQ(js.code, 0) << js.output;
  const auto j = nlohmann::json::parse(js.output.substr(js.output.find('{')));
  ASSERT_EQ(j["robustness"].size(), 1u);
  const auto& rv = j["robustness"][0];
  EXPECT_EQ(rv["base"], "corridor");
  ASSERT_EQ(rv["axes"].size(), 2u);
  EXPECT_EQ(rv["axes"][0]["axis"], "drop_frames");
  EXPECT_EQ(rv["axes"][1]["axis"], "image_noise");
  EXPECT_EQ(rv["axes"][1]["levels"], nlohmann::json::parse("[0, 4, 12]"));
  ASSERT_EQ(rv["axes"][1]["pipelines"].size(), 6u);
  for (const auto& [p, cur] : rv["axes"][1]["pipelines"].items()) {
    ASSERT_EQ(cur["ate_rmse"].size(), 3u) << p;
    EXPECT_TRUE(cur["ate_rmse"][0].is_object()) << p << ": the clean corridor is tracked";
  }
  ASSERT_EQ(j["sweeps"].size(), 1u);
  EXPECT_EQ(j["sweeps"][0]["combinations"].size(), 6u);

  const CliRun md = bench({"report", d + "/results/t"}, d + "/report-md.log");
  EXPECT_NE(md.output.find("## Robustness: corridor"), std::string::npos) << md.output;
  EXPECT_NE(md.output.find("### image_noise"), std::string::npos);
  EXPECT_NE(md.output.find("Breaks at: rgbd[max_keypoints=300,ratio=0.6]: "), std::string::npos) << md.output;

  // The page bench run wrote: the sweep and robustness sections with their plots.
  const std::string html = readFile(d + "/results/t/index.html");
  for (const char* id : {"id=\"sweeps\"", "id=\"robustness\"", "id=\"sweep-rgbd-ratio\"", "id=\"robustness-corridor-image_noise-ate\"",
                         "id=\"robustness-corridor-drop_frames-registered\"", "<polygon class=\"band\""})
    EXPECT_NE(html.find(id), std::string::npos) << id;

  const CliRun f = bench({"report", d + "/results/t", "--figures", d + "/figures"}, d + "/figures.log");
  ASSERT_EQ(f.code, 0) << f.output;
  for (const char* name : {"sweep_rgbd_ratio", "sweep_rgbd_max_keypoints", "robustness_corridor_image_noise", "robustness_corridor_drop_frames"})
    for (const char* ext : {".pdf", ".png"}) EXPECT_GT(fs::file_size(d + "/figures/" + name + ext), 5000u) << name << ext;

  // Two repeats now: the dry run counts the new ones and estimates them from the first.
  writeText(d, "run.yaml", "repeats: 2\n" + config);
  const CliRun dry2 = bench({"run", "--dry-run", "--resume", cfg}, d + "/dry2.log");
  ASSERT_EQ(dry2.code, 0) << dry2.output;
  EXPECT_NE(dry2.output.find("2 repeats: 48 runs, 24 to run"), std::string::npos) << dry2.output;
  EXPECT_NE(dry2.output.find("with 2 at once"), std::string::npos) << dry2.output;
  EXPECT_NE(dry2.output.find("from earlier runs of 24 of the 24"), std::string::npos) << dry2.output;
  // #45: the estimate's value, not only its words: each new repeat takes what its cell's first
  // took (timing.wall_s), summed, and spread over the two slots longest first.
  std::vector<double> took;
  for (const auto& e : fs::recursive_directory_iterator(d + "/results/t/runs"))
    if (e.path().filename() == "metrics.json") took.push_back(nlohmann::json::parse(readFile(e.path().string()))["timing"]["wall_s"].get<double>());
  ASSERT_EQ(took.size(), 24u);
  double total = 0;
  for (double t : took) total += t;
  std::sort(took.rbegin(), took.rend());
  double slot[2] = {0, 0};
  for (double t : took) *std::min_element(slot, slot + 2) += t;
  auto words = [](double sec) {
    char b[64];
    if (sec < 90)
      std::snprintf(b, sizeof b, "%.0f s", sec);
    else
      std::snprintf(b, sizeof b, "%.0f min", sec / 60);
    return std::string(b);
  };
  EXPECT_NE(dry2.output.find("# estimated time: " + words(std::max(slot[0], slot[1])) + " with 2 at once (" + words(total) + " of run time)"),
            std::string::npos)
      << dry2.output << "\nwant " << words(std::max(slot[0], slot[1])) << " / " << words(total);
}

TEST(Perturb, AHundredCellSweepIsCountedAndGoesToSlurmAsOneArray) {
  const std::string d = scratchDir("perturb-big");
  const std::string data = generatedCorridorFolder("perturb-big-data", 4, 64, 48);
  const std::string cfg = writeText(d, "big.yaml",
                                    tinyConfig(d + "/results", data,
                                               "  - name: rgbd\n    type: rgbd\n    sweep: {max_keypoints: [100, 200, 300, 400, 500], "
                                               "ratio: [0.5, 0.6, 0.7, 0.8, 0.9], loop_k: [0, 1, 2, 3, 4]}\n"));
  const CliRun local = bench({"run", "--dry-run", "--jobs", "2", cfg}, d + "/local.log");
  ASSERT_EQ(local.code, 0) << local.output;
  EXPECT_NE(local.output.find("= 125 cells, 1 repeat: 125 runs, 125 to run"), std::string::npos) << local.output.substr(0, 400);
  const CliRun slurm = bench({"run", "--dry-run", "--executor", "slurm", cfg}, d + "/slurm.log");
  ASSERT_EQ(slurm.code, 0) << slurm.output.substr(0, 2000);
  EXPECT_NE(slurm.output.find("#SBATCH --array=0-124"), std::string::npos) << slurm.output.substr(0, 2000);
}

}  // namespace
}  // namespace bench
