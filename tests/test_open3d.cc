// The open3d pipeline (#46): Open3D 0.16's frame-to-frame RGB-D odometry and TSDF fusion, in its
// own executable (bench-open3d), through bench run on the generated corridor (120 frames of
// 320x240, exact depth). The bounds are about twice what was measured at rev 6c24ecf (hybrid:
// ATE 4.3 mm, C2M mean 14.9 mm with 2 cm voxels; icp: ATE 18.6 mm), so a broken pose convention,
// a lost frame or a wrong depth scale fails them. A dataset without depth is refused before
// anything runs, naming the pipeline.
#include <gtest/gtest.h>

#include <filesystem>

#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

TEST(Open3dPipeline, OdometryAndFusionOnTheCorridor) {
  const std::string d = scratchDir("open3d");
  const std::string cfg =
      writeText(d, "config.yaml",
                "name: o3d\noutput: " + d +
                    "/results\ntimeout: 900\ndatasets:\n  - {name: corridor, type: synthetic, synthetic: {frames: 120, width: 320, "
                    "height: 240}}\npipelines:\n  - {name: open3d, type: open3d, params: {voxel: 0.02, sdf_trunc: 0.08}}\n"
                    "  - {name: open3d-icp, type: open3d, params: {odometry: icp, fuse: false}}\n");
  const CliRun r = bench({"run", "--quiet", "--no-db", "--jobs", "2", cfg}, d + "/run.log");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string runs = d + "/results/o3d/runs/corridor/";
  const nlohmann::json h = metrics(runs + "open3d/rep-0"), icp = metrics(runs + "open3d-icp/rep-0");
  for (const nlohmann::json* m : {&h, &icp}) {
    ASSERT_EQ((*m)["status"], "ok") << m->dump(1).substr(0, 2000);
    EXPECT_EQ((*m)["eval"]["registered"]["matched_frames"], 120);
    EXPECT_EQ((*m)["extra"]["odometry_failed_frames"], 0);
    EXPECT_FALSE(m->contains("diverged"));
  }
  EXPECT_LT(h["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 0.008);
  EXPECT_GT(h["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 1e-4) << "an estimate, not the ground truth";
  EXPECT_LT(icp["eval"]["ape"]["translation_m"]["rmse"].get<double>(), 0.035);
  EXPECT_LT(h["c2m"]["mean_abs_m"].get<double>(), 0.03) << "the TSDF cloud lies on the corridor's walls";
  EXPECT_GT(h["extra"]["cloud_points"].get<int>(), 10000);
  EXPECT_TRUE(fs::exists(runs + "open3d/rep-0/cloud.ply"));
  EXPECT_FALSE(icp.contains("c2m")) << "fuse: false makes no cloud";
  EXPECT_NE(readFile(runs + "open3d/rep-0/versions.json").find("\"open3d\": \"0.16"), std::string::npos);

  // Colour only: the corridor's frames without their depth, refused before any run, naming the pair.
  const std::string data = d + "/colour-only";
  fs::create_directories(data);
  for (const auto& e : fs::directory_iterator(d + "/results/_data"))
    for (const char* f : {"rgb", "rgb.txt", "groundtruth.txt", "intrinsics.txt"})
      fs::copy(e.path() / f, fs::path(data) / f, fs::copy_options::recursive);
  const std::string colour = writeText(d, "colour.yaml",
                                       "name: colour\noutput: " + d + "/results\ndatasets:\n  - {name: colour, type: tum, path: " + data +
                                           "}\npipelines:\n  - {name: open3d, type: open3d}\n");
  const CliRun refused = bench({"run", "--quiet", "--no-db", colour}, d + "/colour.log");
  EXPECT_EQ(refused.code, 2) << refused.output;
  EXPECT_NE(refused.output.find("dataset 'colour' / pipeline 'open3d': dataset 'colour' has no depth"), std::string::npos) << refused.output;
  // --dry-run checks the same (#47: a plan that cannot run is an error before it is printed).
  const CliRun dry = bench({"run", "--dry-run", colour}, d + "/colour-dry.log");
  EXPECT_EQ(dry.code, 2) << dry.output;
  EXPECT_NE(dry.output.find("dataset 'colour' / pipeline 'open3d': dataset 'colour' has no depth"), std::string::npos) << dry.output;
}

}  // namespace
}  // namespace bench
