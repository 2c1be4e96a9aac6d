// The VisualSFM pipeline with a stand-in executable (VisualSFM cannot be installed here): a
// script that checks the command line it is given and writes the NVM a perfect reconstruction
// would (the corridor's ground truth, world-to-camera rotation and centre, at another scale and
// frame), minus one frame. The cell is a normal run: trajectory, cloud, evaluation, notes.
#include <gtest/gtest.h>

#include <filesystem>

#include "datasets/loaders/registry.h"
#include "src/io/nvm.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

TEST(Vsfm, StandInExecutableMakesANormalCell) {
  const std::string d = scratchDir("vsfm");
  const std::string data = generatedCorridorFolder("vsfm-data", 12, 320, 240);
  const Dataset ds = loadFolder("tum", data, "tiny");
  // The reconstruction VisualSFM would return: every frame but the last, in a frame of its own
  // (scaled by 2.5, turned, moved), with a few points.
  Sim3 w;
  w.s = 2.5;
  w.R = Eigen::AngleAxisd(0.4, Vec3(0, 1, 0)).toRotationMatrix();
  w.t = Vec3(1, -2, 3);
  NvmFile f;
  NvmModel m;
  for (std::size_t i = 0; i + 1 < ds.frames.size(); ++i) {
    const Pose& p = *ds.frames[i].gt;
    NvmCamera c;
    char name[64];
    std::snprintf(name, sizeof name, "/some/where/%06zu.png", i);
    c.name = name;
    c.focal = ds.K.fx;
    const Mat3 R = w.R * p.block<3, 3>(0, 0);
    c.rotation = Eigen::Quaterniond(Mat3(R.transpose()));
    c.center = w.apply(Vec3(p.block<3, 1>(0, 3)));
    m.cameras.push_back(c);
  }
  for (int k = 0; k < 5; ++k) m.points.push_back({Vec3(k, 0, 1), {10, 20, 30}, {{0, k, 1.0, 2.0}}});
  f.models.push_back(m);
  NvmModel small;  // a second, smaller model: the largest one counts
  small.cameras.push_back(m.cameras.front());
  f.models.push_back(small);
  writeNvm(d + "/answer.nvm", f);
  const std::string script = writeText(d, "VisualSFM",
                                       "#!/bin/sh\n"
                                       "echo \"$@\" > " +
                                           d +
                                           "/argv.txt\n"
                                           "case \"$1\" in sfm*) ;; *) echo 'not sfm' >&2; exit 3;; esac\n"
                                           "test \"$(wc -l < \"$2\")\" -eq 12 || { echo 'wrong image list' >&2; exit 4; }\n"
                                           "for f in $(cat \"$2\"); do test -r \"$f\" || exit 5; done\n"
                                           "cp " +
                                           d + "/answer.nvm \"$3\"\n");
  fs::permissions(script, fs::perms::owner_all);
  const std::string cfg = writeText(d, "run.yaml",
                                    tinyConfig(d + "/results", data,
                                               "  - name: vsfm\n    type: vsfm\n    params: {binary: " + script +
                                                   ", extra_args: '--verbose 1'}\n"
                                                   "  - name: vsfm-missing\n    type: vsfm\n    params: {binary: " +
                                                   d + "/not-installed/VisualSFM}\n"));
  const CliRun r = bench({"run", "--quiet", cfg}, d + "/run.log");
  EXPECT_EQ(r.code, 1) << r.output;  // the missing one fails, the other is a normal run
  const auto ok = metrics(d + "/results/t/runs/tiny/vsfm/rep-0");
  ASSERT_EQ(ok["status"], "ok") << ok.dump(1);
  EXPECT_LT(ok["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-6);
  EXPECT_NEAR(ok["eval"]["registered"]["fraction"].get<double>(), 11.0 / 12, 1e-12);
  EXPECT_EQ(ok["extra"]["registered_images"], 11);
  EXPECT_EQ(ok["extra"]["models"], 2);
  EXPECT_NE(ok["notes"].dump().find("not registered by VisualSFM"), std::string::npos) << ok["notes"];
  EXPECT_TRUE(fs::exists(d + "/results/t/runs/tiny/vsfm/rep-0/cloud.ply"));
  // The command line: sfm with the dataset's intrinsics (principal point from the pixel corner),
  // the image list, the output, the extra arguments.
  const std::string argv = readFile(d + "/argv.txt");
  char k[160];
  std::snprintf(k, sizeof k, "sfm+k=%.10g,%.10g,%.10g,%.10g ", ds.K.fx, ds.K.cx + 0.5, ds.K.fy, ds.K.cy + 0.5);
  EXPECT_EQ(argv.rfind(k, 0), 0u) << argv;
  EXPECT_NE(argv.find("model.nvm --verbose 1"), std::string::npos) << argv;
  const auto missing = metrics(d + "/results/t/runs/tiny/vsfm-missing/rep-0");
  EXPECT_EQ(missing["status"], "failed");
  EXPECT_NE(missing.dump().find("not a Debian package"), std::string::npos) << missing.dump(1);
}

TEST(Vsfm, OptionsAreChecked) {
  const std::string d = scratchDir("vsfm-options");
  const std::string cfg = writeText(
      d, "run.yaml", tinyConfig(d + "/results", scratchDir("vsfm-options-data"), "  - name: v\n    type: vsfm\n    params: {calibration: guess}\n"));
  const CliRun r = bench({"run", cfg}, d + "/run.log");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("calibration"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("run.yaml:"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace bench
