// Determinism where it is possible (#43 item 4): the in-house pipelines give byte-identical
// trajectories for one seed at 1 and 3 threads, through `bench run` as a user runs them. (Until
// rev 07f1c2f the SfM baseline did not: FLANN's randomised kd-trees drew from cv::theRNG(), a
// state per thread, so which worker built which image's index changed the matches; each tree is
// now built from its own seed, src/features/matching.cc.) COLMAP's verification is not
// deterministic whatever its options (docs/history.md, "Reuse"), so it is not tested here.
#include <gtest/gtest.h>

#include <filesystem>

#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

TEST(Determinism, InHousePipelinesGiveTheSameTrajectoryAtOneAndThreeThreads) {
  const std::string d = scratchDir("determinism");
  std::string pipelines;
  for (const std::string threads : {"1", "3"}) {
    pipelines += "  - {name: sfm-" + threads + ", type: sfm, threads: " + threads + "}\n";
    pipelines += "  - {name: sfm-guided-" + threads + ", type: sfm, threads: " + threads +
                 ", params: {guided_matching: true, refine_keypoints: true, upsample: 'on', pairs: exhaustive}}\n";
    pipelines += "  - {name: rgbd-" + threads + ", type: rgbd, threads: " + threads + "}\n";
    pipelines += "  - {name: tracker-" + threads + ", type: tracker, threads: " + threads + "}\n";
  }
  const std::string cfg = writeText(d, "config.yaml",
                                    "name: det\noutput: " + d +
                                        "/results\ntimeout: 900\ndatasets:\n  - {name: corridor, type: synthetic, synthetic: "
                                        "{frames: 24, width: 320, height: 240}}\npipelines:\n" +
                                        pipelines);
  const CliRun r = bench({"run", "--quiet", "--no-db", "--jobs", "2", cfg}, d + "/run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/det/runs/corridor/";
  for (const std::string p : {"sfm", "sfm-guided", "rgbd", "tracker"}) {
    const std::string one = readFile(runs + p + "-1/rep-0/trajectory.txt"), three = readFile(runs + p + "-3/rep-0/trajectory.txt");
    EXPECT_GT(one.size(), 500u) << p;
    EXPECT_EQ(one, three) << p << ": the trajectory differs between 1 and 3 threads";
  }
}

// The same on a scene large enough for the bundle adjustment's threads to show (Castle-simu, 40
// views): at 2 threads the sfm pipeline ran to a different trajectory each time (1e-9 m, and on
// one seed 3.91 against 4.38 mm of ATE) while Ceres solved with 2 threads; it solves with one.
TEST(Determinism, SfmTwiceAtTwoThreadsOnCastleSimuIsTheSame) {
  if (!std::filesystem::exists("/usr/share/visp-images-data/ViSP-images/mbt-depth/Castle-simu/Images"))
    GTEST_SKIP() << "visp-images-data is not installed (scripts/install-deps.sh installs it)";
  const std::string d = scratchDir("determinism-castle");
  const std::string cfg = writeText(d, "config.yaml",
                                    "name: det\noutput: " + d +
                                        "/results\ntimeout: 900\ndatasets:\n  - {name: castle, type: castle}\npipelines:\n"
                                        "  - {name: a, type: sfm, threads: 2, params: {pairs: sequential, window: 8, max_keypoints: 2000}}\n"
                                        "  - {name: b, type: sfm, threads: 2, params: {pairs: sequential, window: 8, max_keypoints: 2000}}\n");
  const CliRun r = bench({"run", "--quiet", "--no-db", cfg}, d + "/run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/det/runs/castle/";
  const std::string a = readFile(runs + "a/rep-0/trajectory.txt"), b = readFile(runs + "b/rep-0/trajectory.txt");
  EXPECT_GT(a.size(), 2000u);
  EXPECT_EQ(a, b) << "the same run twice gave two trajectories";
}

}  // namespace
}  // namespace bench
