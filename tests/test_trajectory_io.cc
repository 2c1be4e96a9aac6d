// Trajectory files: formats, and bad input named by file and line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>

#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/text.h"
#include "tests/test_paths.h"

namespace bench {
namespace {

std::string write(const std::string& dir, const std::string& name, const std::string& text) { return writeText(dir, name, text); }

// The fast number parse of the trajectory readers accepts exactly what strtod does, to the bit.
TEST(TrajectoryIo, FastParseAcceptsWhatStrtodAccepts) {
  for (const char* t : {"1.5",      "+1.5",
                        "-0",       "0",
                        "1e5",      "1.",
                        ".5",       "-.5e-3",
                        "1e400",    "1e-400",
                        "0x1p3",    "nan",
                        "inf",      "-inf",
                        "infinity", "abc",
                        "1.5x",     "++1",
                        "+-1",      "",
                        "+",        "-",
                        "1e",       "3.141592653589793238462643",
                        "4.9e-324", "1.7976931348623157e308",
                        "00012",    "1,5",
                        " 1"}) {
    double a = 0, b = 0;
    const bool ok_a = parseDouble(std::string(t), a), ok_b = parseDoubleView(std::string_view(t), b);
    EXPECT_EQ(ok_a, ok_b) << "'" << t << "'";
    if (ok_a && ok_b && !std::isnan(a)) {
      EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0) << "'" << t << "'";
    }
  }
  std::vector<std::string_view> f;
  splitFieldViews("  1\t2,3 ,, 4\r", true, f);
  EXPECT_EQ(f, (std::vector<std::string_view>{"1", "2", "3", "4"}));
  splitFieldViews("a b", false, f);
  EXPECT_EQ(f, (std::vector<std::string_view>{"a", "b"}));
  splitFieldViews("   ", false, f);
  EXPECT_TRUE(f.empty());
}

TEST(TrajectoryIo, ReadsEveryFormat) {
  const std::string d = scratchDir("trajio");
  const Trajectory tum = readTrajectory(write(d, "a.txt", "# comment\n1.0 1 2 3 0 0 0 1\n2.0 1 2 4 0 0 0.7071068 0.7071068\n"));
  ASSERT_EQ(tum.size(), 2u);
  EXPECT_DOUBLE_EQ(tum.stamps[1], 2.0);
  EXPECT_NEAR(tum.poses[1](0, 1), -1.0, 1e-6);  // 90 degrees about z
  const Trajectory kitti = readTrajectory(write(d, "k.txt", "1 0 0 5 0 1 0 6 0 0 1 7\n"));
  ASSERT_EQ(kitti.size(), 1u);
  EXPECT_FALSE(kitti.hasStamps());
  EXPECT_DOUBLE_EQ(kitti.poses[0](2, 3), 7);
  const Trajectory euroc = readTrajectory(write(d, "e.csv", "#timestamp,x,y,z,qw,qx,qy,qz\n1500000000,1,2,3,1,0,0,0,9,9\n"));
  EXPECT_DOUBLE_EQ(euroc.stamps[0], 1.5);
  EXPECT_DOUBLE_EQ(euroc.poses[0](1, 3), 2);
  // COLMAP images.txt: world-to-camera, stamps from TUM-style names.
  const Trajectory colmap = readTrajectory(write(d, "images.txt",
                                                 "# header\n1 1 0 0 0 1 2 3 1 12.5.png\n10 20 -1\n"
                                                 "2 1 0 0 0 0 0 1 1 11.5.png\n\n"));
  ASSERT_EQ(colmap.size(), 2u);
  EXPECT_DOUBLE_EQ(colmap.stamps[0], 11.5);
  EXPECT_DOUBLE_EQ(colmap.poses[1](0, 3), -1);  // centre = -R^T t
  EXPECT_DOUBLE_EQ(colmap.poses[0](2, 3), -1);
}

TEST(TrajectoryIo, RoundTripTum) {
  const std::string d = scratchDir("trajio-rt");
  Trajectory t;
  t.push(10.25, makePose(Eigen::AngleAxisd(0.4, Vec3(1, 1, 0).normalized()).toRotationMatrix(), Vec3(1, -2, 3)));
  writeTum(d + "/t.txt", t);
  const Trajectory r = readTum(d + "/t.txt");
  EXPECT_LT((r.poses[0] - t.poses[0]).norm(), 1e-8);
}

TEST(TrajectoryIo, BadInputNamesFileAndLine) {
  const std::string d = scratchDir("trajio-bad");
  const std::string p1 = write(d, "bad.txt", "1 0 0 0 0 0 0 1\n2 0 0 x 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readTum(p1); }).find("bad.txt:2: 'x' is not a number"), std::string::npos);
  const std::string p2 = write(d, "nan.txt", "1 0 0 0 0 0 0 1\n2 nan 0 0 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readTum(p2); }).find("nan.txt:2: pose is not finite"), std::string::npos);
  const std::string p3 = write(d, "unsorted.txt", "2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readTum(p3); }).find("unsorted.txt:2: timestamps are not sorted"), std::string::npos);
  const std::string p4 = write(d, "empty.txt", "# nothing\n");
  EXPECT_NE(errorOf([&] { readTum(p4); }).find("no poses"), std::string::npos);
  const std::string p5 = write(d, "short.txt", "1 0 0 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readTum(p5); }).find("short.txt:1: a TUM line has 8 fields"), std::string::npos);
  EXPECT_NE(errorOf([&] { readTum(d + "/missing.txt"); }).find("cannot open"), std::string::npos);
  const std::string p6 = write(d, "kitti.txt", "1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_NE(errorOf([&] { readKitti(p6); }).find("kitti.txt:1: a KITTI line has 12 numbers"), std::string::npos);
}

}  // namespace
}  // namespace bench
