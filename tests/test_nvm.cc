// VisualSFM's NVM files: a model COLMAP 3.8 exports as NVM reads back as the same model read from
// COLMAP's text files (to 1e-9); write/read round trip; several models in one file; bad files
// named by file and line; the trajectory bench eval reads from an NVM file.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

#include "src/io/colmap_model.h"
#include "src/io/nvm.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// A model of `n` cameras on a circle looking inwards, with points seen by several of them.
ColmapModel circleModel(int n, int points) {
  ColmapModel m;
  m.cameras.push_back({1, "PINHOLE", 640, 480, {500.0, 500.0, 320.0, 240.0}});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < n; ++i) {
    const double a = 0.3 * i;
    const Vec3 c(4 * std::sin(a), 0.1 * i, -4 * std::cos(a));
    const Mat3 R_cw = Eigen::AngleAxisd(-a, Vec3::UnitY()).toRotationMatrix() * Eigen::AngleAxisd(0.05 * u(rng), Vec3::UnitX()).toRotationMatrix();
    ColmapImage im;
    im.id = i + 1;
    im.name = std::to_string(1000 + i) + ".500000.png";
    im.cam_from_world = inverseRigid(makePose(R_cw, c));
    m.images.push_back(im);
  }
  for (int k = 0; k < points; ++k) {
    ColmapPoint p;
    p.id = k + 1;
    p.xyz = Vec3(u(rng), u(rng), u(rng));
    p.rgb = {static_cast<std::uint8_t>(k % 256), 100, static_cast<std::uint8_t>(255 - k % 256)};
    for (int i = 0; i < n; i += 2) {
      ColmapImage& im = m.images[static_cast<std::size_t>(i)];
      const Vec3 x = im.cam_from_world.block<3, 3>(0, 0) * p.xyz + im.cam_from_world.block<3, 1>(0, 3);
      im.points2d.push_back({500 * x.x() / x.z() + 320, 500 * x.y() / x.z() + 240});
      im.point3d_ids.push_back(p.id);
      p.track.push_back({im.id, static_cast<long>(im.points2d.size() - 1)});
    }
    m.points.push_back(p);
  }
  return m;
}

TEST(Nvm, ColmapsNvmExportReadsBackAsItsTextModel) {
  if (std::system("colmap -h > /dev/null 2>&1") != 0) GTEST_SKIP() << "colmap is not installed (scripts/install-deps.sh installs it)";
  const std::string d = scratchDir("nvm-colmap");
  writeColmapModel(d + "/txt", circleModel(9, 40));
  const ColmapModel text = readColmapModel(d + "/txt");
  ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
  ASSERT_EQ(
      runCommand({"colmap", "model_converter", "--input_path", d + "/txt", "--output_path", d + "/m.nvm", "--output_type", "NVM"}, d + "/colmap.log"),
      0)
      << readFile(d + "/colmap.log");
  const NvmFile nvm = readNvm(d + "/m.nvm");
  ASSERT_EQ(nvm.models.size(), 1u);
  const NvmModel& m = nvm.models[0];
  ASSERT_EQ(m.cameras.size(), text.images.size());
  for (const ColmapImage& im : text.images) {
    const auto c = std::find_if(m.cameras.begin(), m.cameras.end(), [&](const NvmCamera& x) { return x.name == im.name; });
    ASSERT_NE(c, m.cameras.end()) << im.name;
    EXPECT_NEAR(c->focal, 500.0, 1e-9);
    EXPECT_LT((c->worldFromCam() - inverseRigid(im.cam_from_world)).cwiseAbs().maxCoeff(), 1e-9) << im.name;
  }
  ASSERT_EQ(m.points.size(), text.points.size());
  for (std::size_t k = 0; k < m.points.size(); ++k) {
    const auto p =
        std::find_if(text.points.begin(), text.points.end(), [&](const ColmapPoint& x) { return (x.xyz - m.points[k].xyz).norm() < 1e-9; });
    ASSERT_NE(p, text.points.end()) << k;
    EXPECT_EQ(p->rgb, m.points[k].rgb);
    EXPECT_EQ(p->track.size(), m.points[k].measurements.size());
  }
  // The trajectory bench eval reads from it equals the one from images.txt.
  const Trajectory a = readTrajectory(d + "/m.nvm"), b = readTrajectory(d + "/txt/images.txt");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_DOUBLE_EQ(a.stamps[i], b.stamps[i]);
    EXPECT_LT((a.poses[i] - b.poses[i]).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Nvm, WriteReadRoundTripAndSeveralModels) {
  const std::string d = scratchDir("nvm-rt");
  NvmFile f;
  f.fixed_k = std::array<double, 4>{500, 320, 501, 240};
  for (int models : {3, 5}) {
    NvmModel m;
    for (int i = 0; i < models; ++i) {
      NvmCamera c;
      c.name = "img" + std::to_string(i) + ".jpg";
      c.focal = 500 + i;
      c.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i + 0.01, Vec3(1, 2, 3).normalized()));
      c.center = Vec3(i, -0.5 * i, 1.0 / 3);
      c.radial = -0.01 * i;
      m.cameras.push_back(c);
    }
    NvmPoint p;
    p.xyz = Vec3(0.1, 0.2, 0.3);
    p.rgb = {1, 2, 3};
    p.measurements = {{0, 5, -12.25, 7.5}, {static_cast<long>(models - 1), 9, 3.125, -1}};
    m.points.push_back(p);
    f.models.push_back(m);
  }
  writeNvm(d + "/two.nvm", f);
  const NvmFile g = readNvm(d + "/two.nvm");
  ASSERT_TRUE(g.fixed_k.has_value());
  EXPECT_EQ((*g.fixed_k)[2], 501);
  ASSERT_EQ(g.models.size(), 2u);
  EXPECT_EQ(&g.largest(), &g.models[1]);
  for (std::size_t k = 0; k < 2; ++k)
    for (std::size_t i = 0; i < f.models[k].cameras.size(); ++i) {
      const NvmCamera &a = f.models[k].cameras[i], &b = g.models[k].cameras[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.focal, b.focal);
      EXPECT_EQ(a.radial, b.radial);
      EXPECT_LT((a.worldFromCam() - b.worldFromCam()).cwiseAbs().maxCoeff(), 1e-15);
    }
  EXPECT_EQ(g.models[1].points[0].measurements[1].image, 4);
  EXPECT_EQ(g.models[1].points[0].measurements[0].x, -12.25);
  // VisualSFM's own trailer after the models is not a model.
  std::string text = readFile(d + "/two.nvm");
  text += "#the last part of NVM file points to the PLY files\n#the first number is the number of associated PLY files\n0\n";
  writeText(d, "trailer.nvm", text);
  EXPECT_EQ(readNvm(d + "/trailer.nvm").models.size(), 2u);
  // Names without numbers: the cameras in name order, without stamps.
  const Trajectory t = readTrajectory(d + "/two.nvm");
  EXPECT_EQ(t.size(), 5u);
  EXPECT_FALSE(t.hasStamps());
}

TEST(Nvm, BadFilesNameTheLine) {
  const std::string d = scratchDir("nvm-bad");
  const std::string cam = "a.jpg 500 1 0 0 0 0 0 0 0 0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"NVM_V2\n", "bad.nvm:1: not an NVM file"},
      {"NVM_V3\n\n1\na.jpg 500 0 0 0 0 0 0 0 0 0\n", "bad.nvm:4: camera a.jpg: "},
      {"NVM_V3\n\n1\na.jpg -5 1 0 0 0 0 0 0 0 0\n", "bad.nvm:4: focal length must be positive"},
      {"NVM_V3\n\n1\n" + cam + "1\n0 0 0 255 255 255 1 3 0 1 1\n", "bad.nvm:6: measurement of image 3 but the model has 1 cameras"},
      {"NVM_V3\n\n2\n" + cam, "the file ends where the image name should be"},
      {"NVM_V3\n\n1\n" + cam + "1\n0 0 0 300 0 0 0\n", "bad.nvm:6: colour: '300'"},
      {"NVM_V3\n\n1\na.jpg 500 1 0 0 0 nan 0 0 0 0\n", "bad.nvm:4: camera centre: 'nan' is not a finite number"},
  };
  for (const auto& [text, want] : cases) {
    writeText(d, "bad.nvm", text);
    const std::string e = errorOf([&] { readNvm(d + "/bad.nvm"); });
    EXPECT_NE(e.find(want), std::string::npos) << "want '" << want << "' in: " << e;
  }
  writeText(d, "empty.nvm", "NVM_V3\n\n0\n");
  EXPECT_NE(errorOf([&] { readNvmTrajectory(d + "/empty.nvm"); }).find("no camera"), std::string::npos);
}

}  // namespace
}  // namespace bench
