#include "src/rgbd/depth_offset_estimate.h"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>
#include <ceres/rotation.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "src/sfm/tracks.h"
#include "src/sfm/two_view.h"

namespace bench {

namespace {
using Interpolator = ceres::BiCubicInterpolator<ceres::Grid2D<float, 1>>;

// A landmark in a keyframe's colour camera: cam = angle-axis rotation and translation (world to camera).
template <typename T>
Eigen::Matrix<T, 3, 1> inCamera(const T* cam, const T* X) {
  T p[3];
  ceres::AngleAxisRotatePoint(cam, X, p);
  return Eigen::Matrix<T, 3, 1>(p[0] + cam[3], p[1] + cam[4], p[2] + cam[5]);
}

// The colour camera's reprojection of a landmark.
struct Reprojection {
  Reprojection(const Intrinsics& K, const Eigen::Vector2d& px, double w) : K(K), px(px), w(w) {}
  template <typename T>
  bool operator()(const T* cam, const T* X, T* r) const {
    const Eigen::Matrix<T, 3, 1> p = inCamera(cam, X);
    if (!(p.z() > T(1e-9))) return false;
    r[0] = (T(K.fx) * p.x() / p.z() + T(K.cx) - T(px.x())) * T(w);
    r[1] = (T(K.fy) * p.y() / p.z() + T(K.cy) - T(px.y())) * T(w);
    return true;
  }
  Intrinsics K;
  Eigen::Vector2d px;
  double w;
};

// The depth camera's reading where the landmark projects from its centre (colour camera + offset)
// against the landmark's depth in the depth camera.
struct DepthReading {
  DepthReading(const Intrinsics& K, const Interpolator& depth, double w) : K(K), depth(depth), w(w) {}
  template <typename T>
  bool operator()(const T* cam, const T* X, const T* offset, T* r) const {
    const Eigen::Matrix<T, 3, 1> p = inCamera(cam, X) - Eigen::Map<const Eigen::Matrix<T, 3, 1>>(offset);
    if (!(p.z() > T(1e-9))) return false;
    T reading;
    depth.Evaluate(T(K.fy) * p.y() / p.z() + T(K.cy), T(K.fx) * p.x() / p.z() + T(K.cx), &reading);  // row, column
    r[0] = (reading - p.z()) * T(w);
    return true;
  }
  Intrinsics K;
  const Interpolator& depth;
  double w;
};

// The depth camera's readings (scale and shift applied), smoothed where they are of one surface:
// each the mean of its valid neighbours within 2 pixels that are within 3 % of it (the sensor's
// noise and quantisation would otherwise make the reading's slope, which moves the offset, noise);
// 0 where there is no reading.
cv::Mat smoothedReadings(const cv::Mat& raw, const DepthRegistration& r, const DepthLiftOptions& lift) {
  cv::Mat z(raw.size(), CV_32F, cv::Scalar(0)), out(raw.size(), CV_32F, cv::Scalar(0));
  for (int y = 0; y < raw.rows; ++y)
    for (int x = 0; x < raw.cols; ++x) {
      const float v = raw.at<float>(y, x);
      const double d = r.scale * v + r.shift;
      if (v > 0 && d >= lift.min_depth && d <= lift.max_depth) z.at<float>(y, x) = static_cast<float>(d);
    }
  constexpr int kR = 2;
  for (int y = 0; y < raw.rows; ++y)
    for (int x = 0; x < raw.cols; ++x) {
      const float c = z.at<float>(y, x);
      if (!(c > 0)) continue;
      double sum = 0;
      int n = 0;
      for (int dy = -kR; dy <= kR; ++dy)
        for (int dx = -kR; dx <= kR; ++dx) {
          const int yy = y + dy, xx = x + dx;
          if (yy < 0 || xx < 0 || yy >= raw.rows || xx >= raw.cols) continue;
          const float v = z.at<float>(yy, xx);
          if (v > 0 && std::abs(v - c) <= 0.03f * c) {
            sum += v;
            ++n;
          }
        }
      out.at<float>(y, x) = static_cast<float>(sum / n);
    }
  return out;
}

// The readings around (x, y) that a bicubic reading there uses are all valid and of one surface.
bool smoothAround(const cv::Mat& d, double x, double y, const DepthLiftOptions& lift) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  if (x0 < 1 || y0 < 1 || x0 + 2 >= d.cols || y0 + 2 >= d.rows) return false;
  float lo = std::numeric_limits<float>::max(), hi = 0;
  for (int r = y0 - 1; r <= y0 + 2; ++r)
    for (int c = x0 - 1; c <= x0 + 2; ++c) {
      const float z = d.at<float>(r, c);
      if (!(z >= lift.min_depth && z <= lift.max_depth)) return false;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  return hi - lo <= 0.03f * lo;
}
}  // namespace

DepthOffsetEstimate estimateDepthOffset(const std::vector<Pose>& world_from_cam, const std::vector<const RgbdFrame*>& frames,
                                        const std::vector<cv::Mat>& raw_depth, const std::vector<VerifiedPair>& links, const std::vector<char>& fixed,
                                        const Intrinsics& K, const KeyframeBaOptions& ba, const DepthLiftOptions& lift,
                                        const DepthRegistration& start, const DepthOffsetSearch& s) {
  s.validate();
  start.validate();
  ba.validate();
  const std::size_t n = frames.size();
  if (raw_depth.size() != n || world_from_cam.size() != n || fixed.size() != n)
    throw std::invalid_argument("estimateDepthOffset: one pose, one fixed flag and one depth map per keyframe");
  DepthOffsetEstimate est;
  est.registration = start;
  if (!(ba.depth_sigma > 0)) {
    est.failure = "depth_sigma is 0: depth has no noise model";
    return est;
  }
  // The depth camera's readings (scale and shift applied), as interpolators.
  std::vector<cv::Mat> depth(n);
  std::vector<std::unique_ptr<ceres::Grid2D<float, 1>>> grids(n);
  std::vector<std::unique_ptr<Interpolator>> interpolators(n);
  std::vector<std::array<double, 6>> params(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (raw_depth[k].type() != CV_32F || !raw_depth[k].isContinuous())
      throw std::invalid_argument("estimateDepthOffset: depth must be continuous CV_32F");
    depth[k] = smoothedReadings(raw_depth[k], start, lift);
    grids[k] = std::make_unique<ceres::Grid2D<float, 1>>(depth[k].ptr<float>(), 0, depth[k].rows, 0, depth[k].cols);
    interpolators[k] = std::make_unique<Interpolator>(*grids[k]);
    const Pose c = inverseRigid(world_from_cam[k]);
    const Eigen::AngleAxisd aa(Eigen::Matrix3d(c.block<3, 3>(0, 0)));
    const Vec3 w = aa.angle() * aa.axis();
    params[k] = {w.x(), w.y(), w.z(), c(0, 3), c(1, 3), c(2, 3)};
  }
  // The keyframe's pose as it stands in the problem.
  auto camOf = [&](int k) {
    const std::array<double, 6>& q = params[static_cast<std::size_t>(k)];
    CameraPose c;
    const Vec3 w(q[0], q[1], q[2]);
    c.R = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() : Eigen::Matrix3d::Identity();
    c.t = Vec3(q[3], q[4], q[5]);
    return c;
  };
  std::vector<int> keypoints(n);
  for (std::size_t k = 0; k < n; ++k) keypoints[k] = static_cast<int>(frames[k]->features.keypoints.size());
  const FeatureTracks tracks = buildTracks(keypoints, links, false);
  struct Obs {
    int camera, point;
    Eigen::Vector2d pixel;
  };
  std::vector<Vec3> points;
  std::vector<Obs> obs;
  for (const std::vector<Feature>& track : tracks.tracks) {
    if (track.size() < 2) continue;
    // From the first keyframe whose feature has a 3D point (lifted with `start`'s registration).
    const auto first = std::find_if(track.begin(), track.end(), [&](const Feature& f) {
      return frames[static_cast<std::size_t>(f.first)]->points[static_cast<std::size_t>(f.second)].allFinite();
    });
    if (first == track.end()) continue;
    const Pose& T = world_from_cam[static_cast<std::size_t>(first->first)];
    const int id = static_cast<int>(points.size());
    points.push_back(T.block<3, 3>(0, 0) * frames[static_cast<std::size_t>(first->first)]->points[static_cast<std::size_t>(first->second)] +
                     T.block<3, 1>(0, 3));
    for (const auto& [k, f] : track) {
      const SurfKeypoint& kp = frames[static_cast<std::size_t>(k)]->features.keypoints[static_cast<std::size_t>(f)];
      obs.push_back({k, id, Eigen::Vector2d(kp.x, kp.y)});
    }
  }
  double offset[3] = {start.offset.x(), start.offset.y(), start.offset.z()};
  // Which observations go in (reprojection within the pixel gate, the depth reading where the
  // landmark projects smooth and within the depth gate), then offset, landmarks and the keyframes'
  // poses adjusted; twice, the second time with the second adjustment's gates. And the rms of the
  // depth residuals in sigmas, for the report.
  auto depthCamera = [&](const Obs& o) {
    const CameraPose c = camOf(o.camera);
    return Vec3(c.toCamera(points[static_cast<std::size_t>(o.point)]) - Vec3(offset[0], offset[1], offset[2]));
  };
  auto depthResidual = [&](const Obs& o, double& sigma) {  // in metres; NaN where there is no smooth reading
    const Vec3 p = depthCamera(o);
    sigma = 0;
    if (!(p.z() > 0)) return std::numeric_limits<double>::quiet_NaN();
    const double x = K.fx * p.x() / p.z() + K.cx, y = K.fy * p.y() / p.z() + K.cy;
    const cv::Mat& d = depth[static_cast<std::size_t>(o.camera)];
    if (!smoothAround(d, x, y, lift)) return std::numeric_limits<double>::quiet_NaN();
    double reading;
    interpolators[static_cast<std::size_t>(o.camera)]->Evaluate(y, x, &reading);
    sigma = ba.depth_sigma * reading * reading;
    return reading - p.z();
  };
  auto rmsDepth = [&] {
    double sum = 0;
    int count = 0;
    for (const Obs& o : obs) {
      double sigma;
      const double r = depthResidual(o, sigma);
      if (!std::isfinite(r)) continue;
      sum += std::min(r * r / (sigma * sigma), 9.0);  // capped at 3 sigmas: a wrong landmark counts as one
      ++count;
    }
    return count ? std::sqrt(sum / count) : std::numeric_limits<double>::infinity();
  };
  est.rmse_depth_sigmas_start = rmsDepth();
  for (int round = 0; round < 2; ++round) {
    const double px_gate = round == 0 ? ba.max_initial_px : ba.max_px;
    const double depth_gate = round == 0 ? 3 * ba.max_depth_sigmas : ba.max_depth_sigmas;
    ceres::Problem::Options po;
    po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
    po.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(po);
    ceres::HuberLoss huber(ba.huber);
    std::vector<int> per_point(points.size(), 0), with_depth(points.size(), 0);
    std::vector<char> reprojects(obs.size(), 0), reads(obs.size(), 0);
    std::vector<double> sigmas(obs.size(), 0);
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Obs& o = obs[i];
      const CameraPose c = camOf(o.camera);
      const Vec3& X = points[static_cast<std::size_t>(o.point)];
      if (!(c.toCamera(X).z() > 0) || reprojectionError(c, K, X, o.pixel) > px_gate) continue;
      reprojects[i] = 1;
      ++per_point[static_cast<std::size_t>(o.point)];
      double& sigma = sigmas[i];
      const double r = depthResidual(o, sigma);
      if (std::isfinite(r) && std::abs(r) <= depth_gate * sigma) {
        reads[i] = 1;
        ++with_depth[static_cast<std::size_t>(o.point)];
      }
    }
    est.landmarks = est.depth_observations = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const Obs& o = obs[i];
      const std::size_t p = static_cast<std::size_t>(o.point);
      if (!reprojects[i] || per_point[p] < 2 || with_depth[p] < 1) continue;  // a landmark seen twice, with a reading
      double* cam = params[static_cast<std::size_t>(o.camera)].data();
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<Reprojection, 2, 6, 3>(new Reprojection(K, o.pixel, 1.0 / ba.pixel_sigma)), &huber,
                               cam, points[p].data());
      if (!reads[i]) continue;
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DepthReading, 1, 6, 3, 3>(
                                   new DepthReading(K, *interpolators[static_cast<std::size_t>(o.camera)], 1.0 / sigmas[i])),
                               &huber, cam, points[p].data(), offset);
      ++est.depth_observations;
    }
    for (std::size_t p = 0; p < points.size(); ++p) est.landmarks += per_point[p] >= 2 && with_depth[p] >= 1 ? 1 : 0;
    if (est.depth_observations < 30 || !problem.HasParameterBlock(offset)) {
      est.failure = "too few landmarks with a depth reading (" + std::to_string(est.depth_observations) + " readings)";
      return est;
    }
    problem.SetManifold(offset, new ceres::SubsetManifold(3, {2}));  // along the axis: held
    bool anchored = false;
    for (std::size_t k = 0; k < n; ++k)
      if (fixed[k] && problem.HasParameterBlock(params[k].data())) {
        problem.SetParameterBlockConstant(params[k].data());
        anchored = true;
      }
    if (!anchored) {
      est.failure = "no held keyframe sees a landmark with a reading";
      return est;
    }
    ceres::Solver::Options so;
    so.linear_solver_type = n <= 300 ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;  // the landmarks eliminated: keyframes and offset are left
    auto* ordering = new ceres::ParameterBlockOrdering;
    for (Vec3& X : points)
      if (problem.HasParameterBlock(X.data())) ordering->AddElementToGroup(X.data(), 0);
    for (std::array<double, 6>& q : params)
      if (problem.HasParameterBlock(q.data())) ordering->AddElementToGroup(q.data(), 1);
    ordering->AddElementToGroup(offset, 1);
    so.linear_solver_ordering.reset(ordering);
    so.max_num_iterations = ba.iterations;
    so.num_threads = std::max(1, ba.threads);
    ceres::Solver::Summary summary;
    ceres::Solve(so, &problem, &summary);
  }
  est.rmse_depth_sigmas = rmsDepth();
  const Vec3 moved = Vec3(offset[0], offset[1], offset[2]) - start.offset;
  if (!(std::abs(moved.x()) <= s.range && std::abs(moved.y()) <= s.range)) {
    char b[160];
    std::snprintf(b, sizeof b, "the estimate (%.1f, %.1f mm) is beyond depth_offset_range of the start", 1000 * offset[0], 1000 * offset[1]);
    est.failure = b;
    return est;
  }
  est.estimated = true;
  est.registration.offset = Vec3(offset[0], offset[1], offset[2]);
  return est;
}

}  // namespace bench
