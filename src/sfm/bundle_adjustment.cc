#include "src/sfm/bundle_adjustment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <cmath>

namespace bench {
namespace {

// The reprojection residual of one observation, weighted: k is fx, fy, cx, cy, adjusted (a
// parameter block of Jets) or held (doubles: no derivatives carried for them).
template <typename T, typename KT>
void reprojectionResidual(const T* cam, const T* point, const KT* k, double u, double v, double w, T* res) {
  T p[3];
  ceres::AngleAxisRotatePoint(cam, point, p);
  p[0] += cam[3];
  p[1] += cam[4];
  p[2] += cam[5];
  if (p[2] <= T(1e-9)) p[2] = T(1e-9);
  res[0] = (k[0] * p[0] / p[2] + k[2] - T(u)) * T(w);
  res[1] = (k[1] * p[1] / p[2] + k[3] - T(v)) * T(w);
}

struct Reprojection {
  Reprojection(double u, double v, double w) : u(u), v(v), w(w) {}
  template <typename T>
  bool operator()(const T* cam, const T* point, const T* k, T* res) const {
    reprojectionResidual(cam, point, k, u, v, w, res);
    return true;
  }
  double u, v, w;
};

// With the intrinsics held: the same residual with 9 derivatives a Jet instead of 13, and no
// parameter block every residual shares.
struct ReprojectionHeldK {
  ReprojectionHeldK(double u, double v, double w, const double* k) : u(u), v(v), w(w), k{k[0], k[1], k[2], k[3]} {}
  template <typename T>
  bool operator()(const T* cam, const T* point, T* res) const {
    reprojectionResidual(cam, point, k, u, v, w, res);
    return true;
  }
  double u, v, w;
  double k[4];
};

struct DepthResidual {
  DepthResidual(double z, double w) : z(z), w(w) {}
  template <typename T>
  bool operator()(const T* cam, const T* point, T* res) const {
    T p[3];
    ceres::AngleAxisRotatePoint(cam, point, p);
    res[0] = (p[2] + cam[5] - T(z)) * T(w);
    return true;
  }
  double z, w;
};

double rmse(const std::vector<CameraPose>& poses, const std::vector<Vec3>& points, const std::vector<BaObservation>& obs, const Intrinsics& K) {
  if (obs.empty()) return 0;
  double s = 0;
  for (const auto& o : obs) {
    const double e = reprojectionError(poses[static_cast<std::size_t>(o.camera)], K, points[static_cast<std::size_t>(o.point)], o.pixel);
    s += std::min(e, 1e3) * std::min(e, 1e3);
  }
  return std::sqrt(s / static_cast<double>(obs.size()));
}

}  // namespace

BaReport bundleAdjust(std::vector<CameraPose>& poses, std::vector<Vec3>& points, const std::vector<BaObservation>& obs, Intrinsics& K,
                      const BaOptions& o) {
  BaReport rep;
  rep.initial_rmse = rmse(poses, points, obs, K);
  std::vector<std::array<double, 6>> cams(poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    Eigen::AngleAxisd aa(poses[i].R);
    const Vec3 w = aa.angle() * aa.axis();
    cams[i] = {w[0], w[1], w[2], poses[i].t[0], poses[i].t[1], poses[i].t[2]};
  }
  double k[4] = {K.fx, K.fy, K.cx, K.cy};
  ceres::Problem problem;
  std::vector<char> used_cam(poses.size(), 0), used_pt(points.size(), 0);
  for (const auto& ob : obs) {
    double* cam = cams[static_cast<std::size_t>(ob.camera)].data();
    double* point = points[static_cast<std::size_t>(ob.point)].data();
    if (o.refine_intrinsics)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<Reprojection, 2, 6, 3, 4>(new Reprojection(ob.pixel.x(), ob.pixel.y(), 1.0 / ob.sigma)),
          new ceres::HuberLoss(o.huber_px), cam, point, k);
    else
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<ReprojectionHeldK, 2, 6, 3>(new ReprojectionHeldK(ob.pixel.x(), ob.pixel.y(), 1.0 / ob.sigma, k)),
          new ceres::HuberLoss(o.huber_px), cam, point);
    if (ob.depth_sigma > 0)
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<DepthResidual, 1, 6, 3>(new DepthResidual(ob.depth, 1.0 / ob.depth_sigma)),
                               new ceres::HuberLoss(o.huber_depth), cam, point);
    used_cam[static_cast<std::size_t>(ob.camera)] = used_pt[static_cast<std::size_t>(ob.point)] = 1;
  }
  if (obs.empty()) return rep;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!used_cam[i]) continue;
    const bool fixed = !o.fixed_cameras.empty() && o.fixed_cameras[i];
    if (fixed) {
      problem.SetParameterBlockConstant(cams[i].data());
    } else if (static_cast<int>(i) == o.gauge_camera) {
      int axis = 3;
      for (int a = 4; a < 6; ++a)
        if (std::abs(cams[i][static_cast<std::size_t>(a)]) > std::abs(cams[i][static_cast<std::size_t>(axis)])) axis = a;
      problem.SetManifold(cams[i].data(), new ceres::SubsetManifold(6, {axis}));
    }
  }
  if (!o.fixed_points.empty())
    for (std::size_t i = 0; i < points.size(); ++i)
      if (used_pt[i] && o.fixed_points[i]) problem.SetParameterBlockConstant(points[i].data());
  ceres::Solver::Options so;
  so.linear_solver_type = o.dense ? ceres::DENSE_SCHUR : ceres::SPARSE_SCHUR;
  so.max_num_iterations = o.max_iterations;
  // One thread: Ceres' threaded evaluation and Schur elimination sum in another order each run,
  // so a run would not be reproducible from its seed (Castle-simu at 2 threads: trajectories
  // differing by 1e-9 m run to run). Measured in docs/pipelines.md ("Reproducible runs").
  so.num_threads = 1;
  so.minimizer_progress_to_stdout = false;
  so.logging_type = ceres::SILENT;
  so.function_tolerance = 1e-6;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!used_cam[i]) continue;
    const Vec3 w(cams[i][0], cams[i][1], cams[i][2]);
    const double angle = w.norm();
    poses[i].R = angle > 1e-15 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Mat3::Identity();
    poses[i].t = Vec3(cams[i][3], cams[i][4], cams[i][5]);
  }
  if (o.refine_intrinsics) K = {k[0], k[1], k[2], k[3]};
  rep.iterations = static_cast<int>(summary.iterations.size());
  rep.converged = summary.termination_type == ceres::CONVERGENCE;
  rep.final_rmse = rmse(poses, points, obs, K);
  return rep;
}

}  // namespace bench
