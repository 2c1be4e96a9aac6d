// Dataset loaders on small fixtures written here, and on the real data when it is present.
#include <gtest/gtest.h>

#include "datasets/images.h"
#include "pipelines/registry.h"
#include "src/util/text.h"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "datasets/loaders/registry.h"
#include "src/core/geometry.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "tests/test_data.h"
#include "tests/test_layouts.h"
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
DatasetSpec spec(const std::string& type, const std::string& path) { return folderSpec(type, path); }

TEST(Loaders, EveryTypeHasALoader) {
  for (const std::string& t : splitFields(knownDatasetTypes(), true)) EXPECT_TRUE(hasDatasetLoader(t)) << t;
  EXPECT_FALSE(hasDatasetLoader("no-such-layout"));
  for (const std::string& t : splitFields(knownPipelineTypes(), true))
    EXPECT_NO_THROW(createPipeline(t, Params(t == "external" ? nlohmann::json{{"command", "true"}} : nlohmann::json::object(), "params"))) << t;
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
  const std::string e = errorOf([&] { loadDataset(spec("tum", d)); });
  EXPECT_NE(e.find("rgb.txt:2"), std::string::npos) << e;
}

TEST(Loaders, MissingImageIsNamed) {
  const std::string d = scratchDir("tum-missing");
  text(d + "/rgb.txt", "1.0 rgb/missing.png\n");
  text(d + "/intrinsics.txt", "500 500 320 240\n");
  const std::string e = errorOf([&] { loadDataset(spec("tum", d)); });
  EXPECT_NE(e.find("missing.png"), std::string::npos) << e;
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

// Every reader and loader with a rotation that is not its own transpose (issue 21: all fixtures had
// the identity): the same camera-to-world pose written in each format's own convention must come
// back as that pose. A reader that transposed R, inverted a pose it should not (or failed to
// invert a world-to-camera one), or read a quaternion in the wrong order fails here.
TEST(Loaders, OrientationConventionsWithANonIdentityRotation) {
  const Mat3 R = Eigen::AngleAxisd(0.6, Vec3(1, 2, 3).normalized()).toRotationMatrix();  // camera-to-world
  const Vec3 C(0.7, -1.2, 2.5);                                                          // camera centre
  ASSERT_GT((R - R.transpose()).norm(), 0.5);
  const Eigen::Quaterniond q(R);
  const Mat3 Rcw = R.transpose();
  const Vec3 tcw = -Rcw * C;
  const Eigen::Quaterniond qcw(Rcw);
  auto expectPose = [&](const Pose& T, const std::string& what) {
    EXPECT_LT((T.block<3, 3>(0, 0) - R).norm(), 1e-6) << what << ": rotation\n" << T;
    EXPECT_LT((T.block<3, 1>(0, 3) - C).norm(), 1e-6) << what << ": position\n" << T;
  };
  auto num = [](double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.12f", x);
    return std::string(b);
  };
  const std::string d = scratchDir("conventions");
  // TUM: stamp tx ty tz qx qy qz qw, camera-to-world.
  text(d + "/tum.txt", "1.0 " + num(C.x()) + " " + num(C.y()) + " " + num(C.z()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z()) + " " +
                           num(q.w()) + "\n2.0 0 0 0 0 0 0 1\n");
  expectPose(readTum(d + "/tum.txt").poses[0], "TUM");
  // EuRoC: timestamp[ns], p, then q as w x y z.
  text(d + "/euroc.csv", "#timestamp, p_x, p_y, p_z, q_w, q_x, q_y, q_z\n1000000000," + num(C.x()) + "," + num(C.y()) + "," + num(C.z()) + "," +
                             num(q.w()) + "," + num(q.x()) + "," + num(q.y()) + "," + num(q.z()) + "\n2000000000,0,0,0,1,0,0,0\n");
  expectPose(readEuroc(d + "/euroc.csv").poses[0], "EuRoC");
  // KITTI: the 3x4 camera-to-world matrix, row-major.
  std::string kitti;
  for (int r = 0; r < 3; ++r) kitti += num(R(r, 0)) + " " + num(R(r, 1)) + " " + num(R(r, 2)) + " " + num(C[r]) + (r < 2 ? " " : "\n");
  text(d + "/kitti.txt", kitti + "1 0 0 0 0 1 0 0 0 0 1 0\n");
  expectPose(readKitti(d + "/kitti.txt").poses[0], "KITTI");
  // COLMAP images.txt: world-to-camera (qvec w x y z, tvec), inverted on reading.
  const std::string colmap_line =
      num(qcw.w()) + " " + num(qcw.x()) + " " + num(qcw.y()) + " " + num(qcw.z()) + " " + num(tcw.x()) + " " + num(tcw.y()) + " " + num(tcw.z());
  text(d + "/images.txt", "# images\n1 " + colmap_line + " 1 1.000000.png\n\n2 1 0 0 0 0 0 0 1 2.000000.png\n\n");
  expectPose(readColmapImages(d + "/images.txt").poses[0], "COLMAP images.txt");
  // 7-Scenes: frame-XXXXXX.pose.txt, the 4x4 camera-to-world matrix.
  const std::string s7 = d + "/7scenes";
  std::string m4;
  for (int r = 0; r < 3; ++r) m4 += num(R(r, 0)) + " " + num(R(r, 1)) + " " + num(R(r, 2)) + " " + num(C[r]) + "\n";
  for (int i = 0; i < 2; ++i) {
    char b[64];
    std::snprintf(b, sizeof b, "/frame-%06d", i);
    image(s7 + b + ".color.png");
    cv::imwrite(s7 + b + ".depth.png", cv::Mat(48, 64, CV_16U, cv::Scalar(1500)));
    text(s7 + b + ".pose.txt", m4 + "0 0 0 1\n");
  }
  expectPose(*loadDataset(spec("7scenes", s7)).frames[0].gt, "7-Scenes");
  // Strecha: K, distortion, then R (camera-to-world) and the camera centre C.
  const std::string st = d + "/strecha";
  std::string rc;
  for (int r = 0; r < 3; ++r) rc += num(R(r, 0)) + " " + num(R(r, 1)) + " " + num(R(r, 2)) + "\n";
  for (const char* n : {"0000.jpg", "0001.jpg"}) {
    image(st + "/images/" + n);
    text(st + "/gt_dense_cameras/" + std::string(n) + ".camera",
         "2759.48 0 1520.69\n0 2764.16 1006.81\n0 0 1\n0 0 0\n" + rc + num(C.x()) + " " + num(C.y()) + " " + num(C.z()) + "\n3072 2048\n");
  }
  expectPose(*loadDataset(spec("strecha", st)).frames[0].gt, "Strecha");
  // ETH3D: COLMAP's world-to-camera images.txt under dslr_calibration_undistorted/.
  const std::string e3 = d + "/eth3d";
  image(e3 + "/images/dslr_images_undistorted/DSC_0001.JPG");
  image(e3 + "/images/dslr_images_undistorted/DSC_0002.JPG");
  text(e3 + "/dslr_calibration_undistorted/cameras.txt", "0 PINHOLE 6048 4032 3400 3401 3000 2000\n");
  text(e3 + "/dslr_calibration_undistorted/images.txt", "1 " + colmap_line +
                                                            " 0 dslr_images_undistorted/DSC_0001.JPG\n\n"
                                                            "2 1 0 0 0 0 0 0 0 dslr_images_undistorted/DSC_0002.JPG\n\n");
  expectPose(*loadDataset(spec("eth3d", e3)).frames[0].gt, "ETH3D");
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
  auto messageOf = [](const DatasetSpec& s) {
    try {
      loadDataset(s);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string unknown = messageOf(spec("nope", "/tmp"));
  EXPECT_NE(unknown.find("'nope'"), std::string::npos) << unknown;
  for (const char* known : {"tum", "7scenes", "strecha", "castle", "synthetic"}) EXPECT_NE(unknown.find(known), std::string::npos) << unknown;
  const std::string missing = messageOf(spec("tum", "/definitely/not/here"));
  EXPECT_NE(missing.find("/definitely/not/here"), std::string::npos) << missing;
}

// EuRoC's ground truth is the body's (IMU) pose; the loader gives the camera's through cam0's
// T_BS. At the first frame the body is at (0, 2, 3) with no rotation, so by hand the camera is
// at (0, 2, 3) + t_BS and looks along the third column of R_BS.
TEST(Loaders, EurocGroundTruthIsMovedFromTheBodyToTheCamera) {
  const std::string d = scratchDir("euroc");
  layouts::writeEuroc(d, 6);
  Dataset ds = loadDataset(spec("euroc", d));
  ASSERT_EQ(ds.frames.size(), 6u);
  EXPECT_NEAR(ds.frames[0].stamp, 1403636579.763555584, 1e-6);
  EXPECT_NEAR(ds.frames[1].stamp - ds.frames[0].stamp, 0.05, 1e-6);
  EXPECT_DOUBLE_EQ(ds.K.fx, 458.654);
  EXPECT_DOUBLE_EQ(ds.K.cy, 248.375);
  EXPECT_EQ(ds.K.width, 64);
  ASSERT_EQ(ds.distortion.size(), 4u);
  EXPECT_DOUBLE_EQ(ds.distortion[0], -0.28340811);
  ASSERT_TRUE(ds.frames[0].gt.has_value());
  const Pose& c0 = *ds.frames[0].gt;
  EXPECT_NEAR(c0(0, 3), -0.0216401454975, 1e-9);
  EXPECT_NEAR(c0(1, 3), 1.935323013232, 1e-9);
  EXPECT_NEAR(c0(2, 3), 3.00981073058949, 1e-9);
  EXPECT_NEAR(c0(0, 2), 0.00414029679422, 1e-9);
  EXPECT_NEAR(c0(1, 2), 0.025715529948, 1e-9);
  EXPECT_NEAR(c0(2, 2), 0.999660727178, 1e-9);
  // Frame 4 (t = 0.2 s): the body at (0.02, 2, 3) turned 0.02 rad about z; the camera's centre is
  // the body's plus the turned lever arm: x = 0.02 + cos(0.02) tx - sin(0.02) ty.
  const Pose& c4 = *ds.frames[4].gt;
  EXPECT_NEAR(c4(0, 3), 0.02 + std::cos(0.02) * -0.0216401454975 - std::sin(0.02) * -0.064676986768, 1e-8);
  EXPECT_NEAR(c4(1, 3), 2 + std::sin(0.02) * -0.0216401454975 + std::cos(0.02) * -0.064676986768, 1e-8);
  // The full 200 Hz ground truth is moved too.
  ASSERT_GT(ds.ground_truth.size(), 40u);
  EXPECT_NEAR(ds.ground_truth.poses[4](2, 3), 3.00981073058949, 1e-9);  // t = 0: the 5th line
  // Images are undistorted on load: the grey image differs from the file, with the same size.
  const cv::Mat raw = cv::imread(ds.frames[0].image, cv::IMREAD_GRAYSCALE);
  const cv::Mat und = loadGray(ds, 0);
  ASSERT_EQ(und.size(), raw.size());
  EXPECT_GT(cv::norm(raw, und, cv::NORM_L1), 1000.0);
}

TEST(Loaders, EurocBadFilesAreNamed) {
  const std::string d = scratchDir("euroc-bad");
  layouts::writeEuroc(d, 3);
  text(d + "/mav0/cam0/data.csv", "#timestamp [ns],filename\n1403636579763555584,a.png\nnot-a-time,b.png\n");
  std::string e = errorOf([&] { loadDataset(spec("euroc", d)); });
  EXPECT_NE(e.find("data.csv:3"), std::string::npos) << e;
  layouts::writeEuroc(d, 3);
  text(d + "/mav0/cam0/sensor.yaml",
       "%YAML:1.0\ncamera_model: pinhole\nintrinsics: [1, 2, 3, 4]\nresolution: [64, 48]\n"
       "distortion_model: equidistant\ndistortion_coefficients: [0.1, 0.2, 0.3, 0.4]\n");
  e = errorOf([&] { loadDataset(spec("euroc", d)); });
  EXPECT_NE(e.find("equidistant"), std::string::npos) << e;
}

TEST(Loaders, KittiPosesFramesAndCalibration) {
  const std::string d = scratchDir("kitti");
  layouts::writeKitti(d, "03", 5);
  Dataset ds = loadDataset(spec("kitti", d + "/dataset/sequences/03"));
  ASSERT_EQ(ds.frames.size(), 5u);
  EXPECT_DOUBLE_EQ(ds.K.fx, 718.856);
  EXPECT_DOUBLE_EQ(ds.K.cx, 607.1928);
  EXPECT_DOUBLE_EQ(ds.K.cy, 185.2157);
  EXPECT_EQ(ds.K.width, 96);
  EXPECT_NEAR(ds.frames[3].stamp, 0.310914, 1e-9);
  ASSERT_TRUE(ds.frames[3].gt.has_value());
  EXPECT_NEAR((*ds.frames[3].gt)(2, 3), 2.4, 1e-12);
  EXPECT_NEAR((*ds.frames[3].gt)(0, 3), 0.0, 1e-12);  // image_0: the poses' own camera
  EXPECT_TRUE(ds.distortion.empty());                 // rectified
}

// With the colour camera (image_2 only), the poses of the grey camera move to it: P2 puts it
// t = K^-1 P2[:,3] = (0.0599389, -0.0011306, 0.0037798) m from the grey one (x_cam2 = x_cam0 + t),
// so its centre is at -t in the grey camera's frame: 6 cm to the left.
TEST(Loaders, KittiColourCameraPosesAreMovedByItsProjection) {
  const std::string d = scratchDir("kitti2");
  layouts::writeKitti(d, "00", 3, "image_2");
  Dataset ds = loadDataset(spec("kitti", d + "/dataset/sequences/00"));
  ASSERT_EQ(ds.frames.size(), 3u);
  const Pose& p = *ds.frames[2].gt;
  EXPECT_NEAR(p(0, 3), -(45.38225 - 607.1928 * 0.003779761) / 718.856, 1e-9);
  EXPECT_NEAR(p(0, 3), -0.0599389, 1e-6);
  EXPECT_NEAR(p(1, 3), (0.1130887 + 185.2157 * 0.003779761) / 718.856, 1e-9);
  EXPECT_NEAR(p(2, 3), 1.6 - 0.003779761, 1e-9);
}

// The corridor rendered with ICL-NUIM's camera (640x480, f 481.2, centre 319.5 239.5), written in
// the TUM-compatible ICL-NUIM layout; `upside_down`: images and depth stored with the rows
// reversed (the fy < 0 convention).
std::string iclFixture(const std::string& name, bool upside_down, bool reversed_poses = false) {
  static const std::string corridor = [] {
    SyntheticOptions o;
    o.frames = 16;
    o.width = 640;
    o.height = 480;
    o.focal = 481.2;
    const std::string dir = scratchDir("icl-corridor");
    generateSynthetic(dir, o);
    return dir;
  }();
  const Dataset c = loadDataset(spec("tum", corridor));
  const std::string d = scratchDir(name);
  fs::create_directories(d + "/living_room_traj0_frei_png/rgb");
  fs::create_directories(d + "/living_room_traj0_frei_png/depth");
  std::string assoc, gt;
  for (std::size_t i = 0; i < c.frames.size(); ++i) {
    cv::Mat rgb = cv::imread(c.frames[i].image, cv::IMREAD_COLOR), depth = cv::imread(c.frames[i].depth, cv::IMREAD_ANYDEPTH);
    if (upside_down) {
      cv::flip(rgb, rgb, 0);
      cv::flip(depth, depth, 0);
    }
    const std::string n = std::to_string(i);
    cv::imwrite(d + "/living_room_traj0_frei_png/rgb/" + n + ".png", rgb);
    cv::imwrite(d + "/living_room_traj0_frei_png/depth/" + n + ".png", depth);
    assoc += n + " depth/" + n + ".png " + n + " rgb/" + n + ".png\n";
    const Pose& p = *c.frames[reversed_poses ? c.frames.size() - 1 - i : i].gt;
    const Eigen::Quaterniond q(Mat3(p.block<3, 3>(0, 0)));
    char line[256];
    std::snprintf(line, sizeof line, "%zu %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", i, p(0, 3), p(1, 3), p(2, 3), q.x(), q.y(), q.z(), q.w());
    gt += line;
  }
  text(d + "/living_room_traj0_frei_png/associations.txt", assoc);
  text(d + "/livingRoom0.gt.freiburg", gt);  // published beside the archive, as bench data places it
  return d;
}

TEST(Loaders, IclNuimUprightFramesAndGroundTruth) {
  const std::string d = iclFixture("icl-up", false);
  const Dataset ds = loadDataset(spec("icl-nuim", d));
  ASSERT_EQ(ds.frames.size(), 16u);
  EXPECT_FALSE(ds.flip_vertical);
  EXPECT_DOUBLE_EQ(ds.K.fx, 481.2);
  EXPECT_DOUBLE_EQ(ds.K.fy, 480.0);
  EXPECT_NEAR(ds.frames[9].stamp, 0.3, 1e-12);
  ASSERT_TRUE(ds.frames[9].gt.has_value());
  EXPECT_EQ(ds.ground_truth.size(), 16u);
  const cv::Mat file = cv::imread(ds.frames[5].image, cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(loadImage(ds, 5), file, cv::NORM_L1), 0.0);
}

// Stored upside down: the loader finds it from the depth and the poses, and undoes it on load.
TEST(Loaders, IclNuimUpsideDownStorageIsMeasuredAndUndone) {
  const std::string up = iclFixture("icl-up2", false), down = iclFixture("icl-down", true);
  const Dataset a = loadDataset(spec("icl-nuim", up)), b = loadDataset(spec("icl-nuim", down));
  EXPECT_FALSE(a.flip_vertical);
  EXPECT_TRUE(b.flip_vertical);
  EXPECT_EQ(cv::norm(loadImage(a, 7), loadImage(b, 7), cv::NORM_L1), 0.0);
  EXPECT_EQ(cv::norm(loadDepth(a, 7), loadDepth(b, 7), cv::NORM_L1), 0.0);
  EXPECT_TRUE(b.filesNeedConversion());
}

TEST(Loaders, IclNuimGroundTruthThatDisagreesWithTheDepthIsAnError) {
  const std::string d = iclFixture("icl-wrong", false, true);
  const std::string e = errorOf([&] { loadDataset(spec("icl-nuim", d)); });
  EXPECT_NE(e.find("agree with neither"), std::string::npos) << e;
  EXPECT_NE(e.find("livingRoom0.gt.freiburg"), std::string::npos) << e;
}

TEST(Loaders, KittiCountsMustAgree) {
  const std::string d = scratchDir("kitti-bad");
  layouts::writeKitti(d, "00", 4);
  text(d + "/dataset/poses/00.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n");
  const std::string e = errorOf([&] { loadDataset(spec("kitti", d + "/dataset/sequences/00")); });
  EXPECT_NE(e.find("1 poses for 4 images"), std::string::npos) << e;
}

}  // namespace
}  // namespace bench
