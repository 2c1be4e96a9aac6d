#include "src/tracker/initial_pose.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <sstream>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

// The numbers of a file, with their line numbers, comments removed.
std::vector<std::pair<double, int>> numbers(const std::string& path, bool allow_words = false) {
  std::vector<std::pair<double, int>> out;
  for (const auto& [line, text] : readLines(path, "point file", true, false)) {
    std::istringstream ss(text);
    std::string tok;
    while (ss >> tok) {
      double v;
      if (!parseDouble(tok, v)) {
        // ViSP's own pose files end some lines with a word ("V1"); anything else is an error.
        if (allow_words && std::isalpha(static_cast<unsigned char>(tok[0]))) break;
        throw fileError(path, line, "'" + clip(tok) + "' is not a number");
      }
      out.emplace_back(v, static_cast<int>(line));
    }
  }
  return out;
}

}  // namespace

std::vector<Vec3> readVispInitPoints(const std::string& path) {
  const auto n = numbers(path);
  if (n.empty()) throw fileError(path, 0, "empty: expected the number of points, then X Y Z per point");
  const double count = n[0].first;
  if (count != static_cast<int>(count) || count < 0) throw fileError(path, n[0].second, "the number of points must be a whole number");
  const std::size_t k = static_cast<std::size_t>(count);
  if (k < 4) throw fileError(path, n[0].second, std::to_string(k) + " points: the initial pose needs at least 4");
  if (n.size() < 1 + 3 * k) throw fileError(path, n.back().second, "expected " + std::to_string(k) + " points (X Y Z each), found fewer");
  std::vector<Vec3> pts;
  for (std::size_t i = 0; i < k; ++i) pts.emplace_back(n[1 + 3 * i].first, n[2 + 3 * i].first, n[3 + 3 * i].first);
  return pts;
}

std::vector<Eigen::Vector2d> readPixelPoints(const std::string& path) {
  const auto n = numbers(path);
  if (n.size() % 2 != 0) throw fileError(path, n.back().second, "expected pairs 'u v', found an odd count of numbers");
  std::vector<Eigen::Vector2d> px;
  for (std::size_t i = 0; i + 1 < n.size(); i += 2) px.emplace_back(n[i].first, n[i + 1].first);
  return px;
}

Pose readVispPosePose(const std::string& path) {
  const auto n = numbers(path, true);
  if (n.size() < 6) throw fileError(path, n.empty() ? 0 : n.back().second, "a ViSP pose file holds 6 numbers (tx ty tz thetaux thetauy thetauz)");
  Pose cMo = Pose::Identity();
  const Vec3 tu(n[3].first, n[4].first, n[5].first);
  const double angle = tu.norm();
  cMo.block<3, 3>(0, 0) = angle > 0 ? Eigen::AngleAxisd(angle, tu / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  cMo.block<3, 1>(0, 3) = Vec3(n[0].first, n[1].first, n[2].first);
  return inverseRigid(cMo);
}

PnpInit solveInitialPose(const std::vector<Vec3>& world, const std::vector<Eigen::Vector2d>& pixels, const Intrinsics& K, const std::string& what,
                         double max_rms_px) {
  if (world.size() < 4) throw Error(what + ": " + std::to_string(world.size()) + " 3D points; the initial pose needs at least 4");
  if (pixels.size() != world.size())
    throw Error(what + ": " + std::to_string(world.size()) + " 3D points but " + std::to_string(pixels.size()) + " pixel positions");
  std::vector<cv::Point3d> obj;
  std::vector<cv::Point2d> img;
  for (std::size_t i = 0; i < world.size(); ++i) {
    obj.emplace_back(world[i].x(), world[i].y(), world[i].z());
    img.emplace_back(pixels[i].x(), pixels[i].y());
  }
  const cv::Matx33d Km(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat rvec, tvec;
  // EPnP for a start (works for planar and non-planar sets), then Levenberg-Marquardt.
  if (!cv::solvePnP(obj, img, Km, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_EPNP)) throw Error(what + ": PnP found no pose for the points");
  cv::solvePnPRefineLM(obj, img, Km, cv::noArray(), rvec, tvec);
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose cw = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) cw(r, c) = R.at<double>(r, c);
    cw(r, 3) = tvec.at<double>(r);
  }
  double ss = 0;
  for (std::size_t i = 0; i < world.size(); ++i) {
    const Vec3 pc = cw.block<3, 3>(0, 0) * world[i] + cw.block<3, 1>(0, 3);
    if (pc.z() <= 0) throw Error(what + ": point " + std::to_string(i + 1) + " is behind the camera at the solved pose: the points do not match");
    ss += (K.project(pc) - pixels[i]).squaredNorm();
  }
  PnpInit out;
  out.rms_px = std::sqrt(ss / world.size());
  if (out.rms_px > max_rms_px) {
    char b[64];
    std::snprintf(b, sizeof b, "%.1f px", out.rms_px);
    throw Error(what + ": the points do not match the pixel positions (reprojection error " + b + " at the best pose)");
  }
  out.world_from_cam = inverseRigid(cw);
  return out;
}

}  // namespace bench
