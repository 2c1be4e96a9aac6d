// Integrity, second round (#44): nothing a pipeline prints can make a run unrecordable, stop the
// matrix or run as markup in a report; text from outside is made valid in one place.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>

#include "src/core/evaluate.h"
#include "src/io/json_file.h"
#include "src/io/mesh_io.h"
#include "src/util/text.h"
#include "tests/test_cli.h"
#include "tests/test_data.h"
#include "tests/test_paths.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::string write(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(Integrity, OnlyWellFormedUtf8IsKeptAsIs) {
  // Overlong (C0 AF is '/'), a surrogate (ED A0 80), above U+10FFFF (F4 90 80 80), a lone
  // continuation byte, a truncated sequence, a control byte (ESC): each a replacement character.
  const std::string bad = std::string("a\xC0\xAF") + "b\xED\xA0\x80" + "c\xF4\x90\x80\x80" + "d\x80" + "e\xE2\x82" + "f\x1b[31m";
  const std::string v = validText(bad);
  EXPECT_EQ(v,
            "a\xEF\xBF\xBD\xEF\xBF\xBD"
            "b\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD"
            "c\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD"
            "d\xEF\xBF\xBD"
            "e\xEF\xBF\xBD\xEF\xBF\xBD"
            "f\xEF\xBF\xBD[31m");
  // Well-formed text of every length stays, line breaks and tabs too.
  const std::string good = "\xC3\xA9\xE2\x82\xAC\xF0\x9F\x99\x82 line\nnext\ttab \xED\x9F\xBF \xF4\x8F\xBF\xBF";
  EXPECT_EQ(validText(good), good);
  EXPECT_NO_THROW(nlohmann::json::parse(nlohmann::json(v).dump()));
  EXPECT_THROW(nlohmann::json(bad).dump(), nlohmann::json::exception);  // why it matters: the library refuses it
  EXPECT_NO_THROW(jsonText(nlohmann::json{{"stderr", bad}}));           // the harness's writer does not
  EXPECT_EQ(clip(std::string("x\xC0\xAFy")), "x??y");                   // messages: one '?' a bad byte
}

// A pipeline whose stderr holds bytes that are not UTF-8 and markup fails, is recorded as failed
// with its words made safe, the next run of the matrix still runs, every writer escapes the text,
// and --resume finishes the folder instead of stopping at the same run again.
TEST(Integrity, HostileProgramOutputIsRecordedEscapedAndTheMatrixGoesOn) {
  const std::string d = scratchDir("integrity-hostile");
  const std::string data = generatedCorridorFolder("integrity-hostile-data", 12, 160, 120);
  const std::string hostile = write(d + "/hostile.sh",
                                    "printf 'bad \\300\\257 \\355\\240\\200 \\033[31m red\\n' >&2\n"
                                    "echo 'error: <script>alert(1)</script> | cell | `code` & </table>' >&2\n"
                                    "exit 3\n");
  const std::string pipes = "  - name: hostile\n    type: external\n    params: {command: 'sh " + hostile +
                            "'}\n"
                            "  - name: after\n    type: external\n    params: {command: 'cp " +
                            data + "/groundtruth.txt $BENCH_TRAJECTORY'}\n";
  const std::string cfg = write(d + "/c.yaml", tinyConfig(d + "/results", data, pipes));
  const CliRun r = bench({"run", cfg}, d + "/run.log");
  EXPECT_EQ(r.code, 1) << r.output;  // a failed run, not a stopped matrix (2)
  EXPECT_EQ(r.output.find("no more runs are started"), std::string::npos) << r.output;
  const std::string runs = d + "/results/t/runs/tiny/";
  const nlohmann::json m = readJsonFile(runs + "hostile/rep-0/metrics.json");  // valid JSON
  EXPECT_EQ(m["status"], "failed");
  EXPECT_NE(m["stderr_tail"].get<std::string>().find("bad ?? ??? ?[31m red"), std::string::npos) << m["stderr_tail"];
  EXPECT_EQ(readJsonFile(runs + "after/rep-0/metrics.json")["status"], "ok");
  // Every writer: no raw markup from the program's words.
  const std::string md = readFile(d + "/results/t/summary.md");
  EXPECT_EQ(md.find("<script>"), std::string::npos) << md;
  EXPECT_EQ(md.find("</table>"), std::string::npos) << md;
  EXPECT_NE(md.find("&lt;script&gt;alert(1)&lt;/script&gt; \\| cell \\| \\`code\\` &amp; &lt;/table&gt;"), std::string::npos) << md;
  const CliRun rep = bench({"report", d + "/results/t"}, d + "/report.log");
  EXPECT_EQ(rep.output.find("<script>"), std::string::npos) << rep.output;
  EXPECT_NE(rep.output.find("&lt;script&gt;"), std::string::npos) << rep.output;
  const std::string html = readFile(d + "/results/t/index.html");
  EXPECT_EQ(html.find("<script>alert"), std::string::npos);
  EXPECT_EQ(html.find("</table> |"), std::string::npos);
  const CliRun csv = bench({"report", d + "/results/t", "--format", "csv"}, d + "/report.csv");
  EXPECT_EQ(csv.code, 0) << csv.output;
  // --resume reruns the failed run and ends (it failed again, the same way), recording it again.
  const CliRun again = bench({"run", "--resume", cfg}, d + "/resume.log");
  EXPECT_EQ(again.code, 1) << again.output;
  EXPECT_NE(again.output.find("1 ran"), std::string::npos) << again.output;
  EXPECT_EQ(readJsonFile(runs + "hostile/rep-0/metrics.json")["status"], "failed");
}

// Degenerate inputs never print a figure (#44 class 6): a robust alignment without consensus is
// an error, not the least-median hypothesis reported as a result; a threshold from the data is
// never one of rounding noise (a perfect estimate is all inliers); a count that cannot be is an
// error, not a fraction clipped to 1; two poses of one frame register it once.
Trajectory walk(int n) {
  Trajectory t;
  for (int i = 0; i < n; ++i)
    t.push(i, makePose(Eigen::AngleAxisd(0.05 * i, Vec3(0.2, 0.3, 1).normalized()).toRotationMatrix(),
                       Vec3(0.3 * i, 0.5 * std::sin(0.4 * i), 0.2 * std::cos(0.3 * i))));
  return t;
}

TEST(Integrity, DegenerateEvaluationsAreRefusedNotReported) {
  const Trajectory gt = walk(40);
  for (RobustMethod m : {RobustMethod::Ransac, RobustMethod::Huber}) {
    EvalOptions o;
    o.robust.method = m;
    // The truth in another frame and scale: its residuals after the fit are rounding (1e-16 m),
    // and a threshold of a few of them would call half of them outliers.
    Sim3 S;
    S.R = Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix();
    S.t = Vec3(4, -2, 1);
    S.s = 2.5;
    Trajectory moved;
    for (std::size_t i = 0; i < gt.size(); ++i) moved.push(gt.stamps[i], S.apply(gt.poses[i]));
    const EvalResult perfect = evaluate(gt, moved, o);
    EXPECT_EQ(perfect.align_inliers, 40u) << toString(m) << " threshold " << perfect.robust_threshold;
    EXPECT_GE(perfect.robust_threshold, kRobustThresholdFloor * 1.0);
  }
  // Every pose scattered by a metre in a random direction and a threshold of a millimetre: no
  // three poses agree with one alignment.
  Trajectory scattered = gt;
  for (std::size_t i = 0; i < scattered.size(); ++i)
    scattered.poses[i].block<3, 1>(0, 3) += Vec3(std::sin(7.1 * i), std::cos(3.3 * i), std::sin(1.7 * i + 2)).normalized();
  EvalOptions tight;
  tight.robust.method = RobustMethod::Ransac;
  tight.robust.threshold = 0.001;
  EXPECT_NE(errorOf<std::invalid_argument>([&] { (void)evaluate(gt, scattered, tight); }).find("ransac found no consensus"), std::string::npos)
      << "no consensus must not give a result";
  // More frames matched than were asked for cannot be.
  EvalOptions few;
  few.expected_frames = 10;
  EXPECT_NE(
      errorOf<std::invalid_argument>([&] { (void)evaluate(gt, gt, few); }).find("40 ground-truth frames were matched but only 10 were expected"),
      std::string::npos)
      << "40 frames registered of 10 asked for";
  // A pipeline that writes two poses for each of the first 10 frames: 10 frames registered, not 20.
  Trajectory twice;
  for (int i = 0; i < 10; ++i) {
    twice.push(i, gt.poses[static_cast<std::size_t>(i)]);
    twice.push(i + 0.001, gt.poses[static_cast<std::size_t>(i)]);
  }
  EvalOptions evo;
  const EvalResult r = evaluate(gt, twice, evo);
  EXPECT_EQ(r.registered_frames, 10u);
  EXPECT_NEAR(r.registered_fraction, 10.0 / 40, 1e-12);
}

// Bounded work on hostile meshes (#44 class 4): a face of 10^5 vertices (a circle) is read in one
// pass (fanned: n - 2 triangles covering its area), a concave face that large is refused naming
// it, and a concave face below the bound is ear-clipped to the end (the old cap fanned the rest of
// a face after 10,000 ears: triangles outside the outline).
TEST(Integrity, LargePolygonsAreLinearAndConcaveOnesRefused) {
  const std::string d = scratchDir("integrity-obj");
  auto polygon = [&](const std::string& name, int n, double inner) {
    std::string t;
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, r = (i % 2 && inner > 0) ? inner : 1.0;
      t += "v " + std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " 0\n";
    }
    t += "f";
    for (int i = 1; i <= n; ++i) t += " " + std::to_string(i);
    return write(d + "/" + name, t + "\n");
  };
  auto area = [](const TriangleMesh& m) {
    double a = 0;
    for (const auto& t : m.triangles) {
      const Vec3 &p = m.vertices[static_cast<std::size_t>(t[0])], &q = m.vertices[static_cast<std::size_t>(t[1])],
                 &r = m.vertices[static_cast<std::size_t>(t[2])];
      a += 0.5 * (q - p).cross(r - p).norm();
    }
    return a;
  };
  const TriangleMesh circle = readMesh(polygon("circle.obj", 100000, 0));
  EXPECT_EQ(circle.triangles.size(), 99998u);
  EXPECT_NEAR(area(circle), M_PI, 1e-3);
  EXPECT_TRUE(throwsWith([&] { (void)readMesh(polygon("star.obj", 100000, 0.5)); }, "has 100000 vertices and is not convex"))
      << "a concave face of 10^5 vertices must be refused";
  // A star of 500 vertices: ear-clipped to the end, its area exactly the star's.
  const TriangleMesh star = readMesh(polygon("star500.obj", 500, 0.5));
  EXPECT_EQ(star.triangles.size(), 498u);
  const double star_area = 250 * 0.5 * 1.0 * 0.5 * std::sin(2 * M_PI / 500) * 2;  // 500 triangles (centre, v_i, v_i+1)
  EXPECT_NEAR(area(star), star_area, 1e-4 * star_area);
}

}  // namespace
}  // namespace bench
