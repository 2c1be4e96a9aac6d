// Dataset loaders on small fixtures written here, and on the real data when it is present.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "datasets/loaders/registry.h"
#include "src/util/error.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

void image(const std::string& path, int w = 64, int h = 48, int type = CV_8UC3) {
  fs::create_directories(fs::path(path).parent_path());
  cv::Mat m(h, w, type, cv::Scalar::all(100));
  ASSERT_TRUE(cv::imwrite(path, m)) << path;
}
void text(const std::string& path, const std::string& s) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << s;
}
DatasetSpec spec(const std::string& type, const std::string& path) {
  DatasetSpec s;
  s.name = "t";
  s.type = type;
  s.path = path;
  return s;
}

TEST(Loaders, TumAssociatesDepthAndGroundTruth) {
  const std::string d = scratchDir("tum");
  for (const char* t : {"1.000000", "1.033333", "1.066667"}) {
    image(d + "/rgb/" + t + ".png");
    cv::Mat depth(48, 64, CV_16U, cv::Scalar(5000));
    fs::create_directories(d + "/depth");
    ASSERT_TRUE(cv::imwrite(d + "/depth/" + t + ".png", depth));
  }
  text(d + "/rgb.txt", "# color\n1.000000 rgb/1.000000.png\n1.033333 rgb/1.033333.png\n1.066667 rgb/1.066667.png\n");
  text(d + "/depth.txt", "1.001 depth/1.000000.png\n1.034 depth/1.033333.png\n1.066667 depth/1.066667.png\n");
  text(d + "/groundtruth.txt", "0.99 0 0 0 0 0 0 1\n1.0 1 0 0 0 0 0 1\n1.01 2 0 0 0 0 0 1\n1.035 3 0 0 0 0 0 1\n5 9 9 9 0 0 0 1\n");
  text(d + "/intrinsics.txt", "500 501 31.5 23.5\n");
  const Dataset ds = loadDataset(spec("tum", d));
  ASSERT_EQ(ds.frames.size(), 3u);
  EXPECT_EQ(ds.frames[0].depth, d + "/depth/1.000000.png");
  ASSERT_TRUE(ds.frames[1].gt.has_value());
  EXPECT_DOUBLE_EQ((*ds.frames[1].gt)(0, 3), 3);
  EXPECT_DOUBLE_EQ(ds.K.fx, 500);
  EXPECT_EQ(ds.K.width, 64);
  // The ground truth keeps its own rate, cropped to the frames' time span.
  EXPECT_EQ(ds.ground_truth.size(), 4u);
  const cv::Mat depth = loadDepth(ds, 0);
  EXPECT_FLOAT_EQ(depth.at<float>(10, 10), 1.0f);  // 5000 units at factor 5000
  DatasetSpec s = spec("tum", d);
  s.first = 1;
  s.stride = 2;
  s.resize = 0.5;
  const Dataset sub = loadDataset(s);
  ASSERT_EQ(sub.frames.size(), 1u);
  EXPECT_EQ(sub.frames[0].id, 1u);
  EXPECT_EQ(sub.K.width, 32);
  EXPECT_DOUBLE_EQ(sub.K.fx, 250);
  EXPECT_EQ(loadImage(sub, 0).cols, 32);
}

TEST(Loaders, TumMalformedListNamesLine) {
  const std::string d = scratchDir("tum-bad");
  text(d + "/rgb.txt", "1.0 rgb/a.png\nnot-a-number\n");
  try {
    loadDataset(spec("tum", d));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rgb.txt:2"), std::string::npos) << e.what();
  }
}

TEST(Loaders, MissingImageIsNamed) {
  const std::string d = scratchDir("tum-missing");
  text(d + "/rgb.txt", "1.0 rgb/missing.png\n");
  text(d + "/intrinsics.txt", "500 500 320 240\n");
  try {
    loadDataset(spec("tum", d));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
}

TEST(Loaders, StrechaCameraFiles) {
  const std::string d = scratchDir("strecha");
  for (const char* n : {"0000.jpg", "0001.jpg"}) {
    image(d + "/images/" + n);
    text(d + "/gt_dense_cameras/" + std::string(n) + ".camera",
         "2759.48 0 1520.69\n0 2764.16 1006.81\n0 0 1\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-7.8 2.5 1.25\n3072 2048\n");
  }
  const Dataset ds = loadDataset(spec("strecha", d));
  ASSERT_EQ(ds.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(ds.K.fy, 2764.16);
  EXPECT_EQ(ds.K.width, 3072);
  EXPECT_DOUBLE_EQ((*ds.frames[1].gt)(0, 3), -7.8);
  EXPECT_DOUBLE_EQ(ds.frames[1].stamp, 1.0);
}

TEST(Loaders, SevenScenesFrames) {
  const std::string d = scratchDir("7scenes");
  for (int i = 0; i < 3; ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "/frame-%06d", i);
    image(d + b + ".color.png");
    cv::Mat depth(48, 64, CV_16U, cv::Scalar(i == 2 ? 65535 : 1500));
    cv::imwrite(d + b + ".depth.png", depth);
    text(d + b + ".pose.txt", "1 0 0 " + std::to_string(i) + "\n0 1 0 0\n0 0 1 0\n0 0 0 1\n");
  }
  const Dataset ds = loadDataset(spec("7scenes", d));
  ASSERT_EQ(ds.frames.size(), 3u);
  EXPECT_DOUBLE_EQ(ds.K.fx, 585);
  EXPECT_NEAR(ds.frames[2].stamp, 2.0 / 30.0, 1e-12);
  EXPECT_FLOAT_EQ(loadDepth(ds, 0).at<float>(0, 0), 1.5f);
  EXPECT_FLOAT_EQ(loadDepth(ds, 2).at<float>(0, 0), 0.0f);  // 65535: no reading
}

TEST(Loaders, Eth3dColmapGroundTruth) {
  const std::string d = scratchDir("eth3d");
  image(d + "/images/dslr_images_undistorted/DSC_0002.JPG");
  image(d + "/images/dslr_images_undistorted/DSC_0001.JPG");
  text(d + "/dslr_calibration_undistorted/cameras.txt", "# cams\n0 PINHOLE 6048 4032 3400 3401 3000 2000\n");
  text(d + "/dslr_calibration_undistorted/images.txt",
       "# images\n5 1 0 0 0 0 0 1 0 dslr_images_undistorted/DSC_0002.JPG\n1 2 -1\n"
       "4 1 0 0 0 1 0 0 0 dslr_images_undistorted/DSC_0001.JPG\n\n");
  const Dataset ds = loadDataset(spec("eth3d", d));
  ASSERT_EQ(ds.frames.size(), 2u);
  EXPECT_NE(ds.frames[0].image.find("DSC_0001"), std::string::npos);
  EXPECT_DOUBLE_EQ((*ds.frames[0].gt)(0, 3), -1);
  EXPECT_DOUBLE_EQ((*ds.frames[1].gt)(2, 3), -1);
  EXPECT_DOUBLE_EQ(ds.K.fx, 3400);
  EXPECT_DOUBLE_EQ(ds.K.cx, 2999.5);  // COLMAP's pixel-centre convention converted
}

TEST(Loaders, CastleSimuFromDebianPackage) {
  if (!fs::exists(defaultCastlePath())) GTEST_SKIP() << "visp-images-data is not installed (scripts/install-deps.sh installs it)";
  DatasetSpec s = spec("castle", "");
  s.path = defaultCastlePath();
  const Dataset ds = loadDataset(s);
  EXPECT_EQ(ds.frames.size(), 40u);
  EXPECT_DOUBLE_EQ(ds.K.fx, 700);
  EXPECT_EQ(ds.K.width, 640);
  ASSERT_TRUE(ds.frames[0].gt.has_value());
  // Camera_001.txt is cMo; its camera centre in the model frame is -R^T t.
  const Pose c2w = *ds.frames[0].gt;
  EXPECT_NEAR((inverseRigid(c2w))(2, 3), 0.6010702848434448, 1e-6);  // the file's rotation has float precision
  const cv::Mat depth = loadDepth(ds, 0);
  ASSERT_EQ(depth.cols, 640);
  double mn, mx;
  cv::minMaxLoc(depth, &mn, &mx);
  EXPECT_GT(mx, 0.2);
  EXPECT_LT(mx, 2.1);
  EXPECT_FALSE(ds.model.empty());
}

TEST(Loaders, SharedStrechaAndSevenScenes) {
  const std::string root = sharedDir() + "/datasets";
  if (!fs::exists(root)) GTEST_SKIP() << "../shared/datasets is absent: real-data loader checks skipped";
  const Dataset f = loadDataset(spec("strecha", root + "/strecha/fountain-P11"));
  EXPECT_EQ(f.frames.size(), 11u);
  EXPECT_DOUBLE_EQ(f.K.fx, 2759.48);
  EXPECT_EQ(f.K.width, 3072);
  EXPECT_EQ(f.framesWithGroundTruth(), 11u);
  DatasetSpec k = spec("7scenes", root + "/7scenes-redkitchen");
  k.stride = 100;
  const Dataset r = loadDataset(k);
  EXPECT_EQ(r.frames.size(), 6u);
  EXPECT_DOUBLE_EQ(r.K.cx, 320);
  const cv::Mat depth = loadDepth(r, 0);
  EXPECT_EQ(depth.type(), CV_32F);
  EXPECT_EQ(depth.cols, 640);
}

TEST(Loaders, UnknownTypeAndMissingPath) {
  EXPECT_THROW(loadDataset(spec("nope", "/tmp")), Error);
  EXPECT_THROW(loadDataset(spec("tum", "/definitely/not/here")), Error);
}

}  // namespace
}  // namespace bench
