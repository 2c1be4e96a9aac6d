#include "src/core/orientation.h"

#include <cmath>
#include <stdexcept>

namespace bench {
namespace {
// The rotation nearest to M in the Frobenius norm.
Mat3 projectToRotation(const Mat3& M) {
  Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 S = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  return svd.matrixU() * S * svd.matrixV().transpose();
}
// log and exp on SO(3) as rotation vectors.
Vec3 logRotation(const Mat3& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}
Mat3 expRotation(const Vec3& w) {
  const double a = w.norm();
  return a < 1e-15 ? Mat3::Identity() : Mat3(Eigen::AngleAxisd(a, w / a).toRotationMatrix());
}
}  // namespace

Mat3 chordalMean(const std::vector<Mat3>& r) {
  if (r.empty()) throw std::invalid_argument("the mean of no rotations is undefined");
  Mat3 sum = Mat3::Zero();
  for (const Mat3& R : r) sum += R;
  return projectToRotation(sum);
}

namespace {
Mat3 weiszfeld(const std::vector<Mat3>& r, Mat3 m) {
  // Weiszfeld on the tangent space at the current mean: each rotation weighs 1/angle.
  for (int it = 0; it < 100; ++it) {
    Vec3 num = Vec3::Zero();
    double den = 0;
    for (const Mat3& R : r) {
      const Vec3 v = logRotation(m.transpose() * R);
      const double d = v.norm();
      if (d < 1e-12) continue;  // at the mean: no direction (the usual Weiszfeld guard)
      num += v / d;
      den += 1.0 / d;
    }
    if (den == 0) break;
    const Vec3 step = num / den;
    m = m * expRotation(step);
    if (step.norm() < 1e-12) break;
  }
  return m;
}
// At most kMaxOffsetPoses pairs, evenly spread.
void evenSample(const std::vector<Mat3>& all_est, const std::vector<Mat3>& all_gt, std::vector<Mat3>& est, std::vector<Mat3>& gt) {
  const std::size_t n_all = std::min(all_est.size(), all_gt.size());
  const std::size_t n = std::min(n_all, kMaxOffsetPoses);
  est.clear();
  gt.clear();
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = n == n_all ? k : k * (n_all - 1) / (n - 1);
    est.push_back(all_est[i]);
    gt.push_back(all_gt[i]);
  }
}
// The two one-sided fits, from a starting rotation (the previous answer, when alternating).
Mat3 worldFrom(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Mat3* start) {
  std::vector<Mat3> d;
  for (std::size_t i = 0; i < est.size() && i < gt.size(); ++i) d.push_back(gt[i] * est[i].transpose());
  return start ? weiszfeld(d, *start) : weiszfeld(d, chordalMean(d));
}
Mat3 cameraFrom(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Mat3* start) {
  std::vector<Mat3> d;
  for (std::size_t i = 0; i < est.size() && i < gt.size(); ++i) d.push_back(est[i].transpose() * gt[i]);
  return start ? weiszfeld(d, *start) : weiszfeld(d, chordalMean(d));
}
}  // namespace

Mat3 robustRotationMean(const std::vector<Mat3>& r) { return weiszfeld(r, chordalMean(r)); }

Mat3 worldRotationOffset(const std::vector<Mat3>& all_est, const std::vector<Mat3>& all_gt) {
  std::vector<Mat3> est, gt;
  evenSample(all_est, all_gt, est, gt);
  return worldFrom(est, gt, nullptr);
}
Mat3 cameraRotationOffset(const std::vector<Mat3>& all_est, const std::vector<Mat3>& all_gt) {
  std::vector<Mat3> est, gt;
  evenSample(all_est, all_gt, est, gt);
  return cameraFrom(est, gt, nullptr);
}

BothOffsets bothRotationOffsets(const std::vector<Mat3>& all_est, const std::vector<Mat3>& all_gt) {
  std::vector<Mat3> est, gt;
  evenSample(all_est, all_gt, est, gt);
  BothOffsets b;
  b.world = worldFrom(est, gt, nullptr);  // the large one first (an estimate in its own frame)
  std::vector<Mat3> moved(est.size());
  for (int it = 0; it < 100; ++it) {
    for (std::size_t i = 0; i < est.size(); ++i) moved[i] = b.world * est[i];
    const Mat3 camera = cameraFrom(moved, gt, it ? &b.camera : nullptr);
    for (std::size_t i = 0; i < est.size(); ++i) moved[i] = est[i] * camera;
    const Mat3 world = worldFrom(moved, gt, &b.world);
    const double change = rotationAngle(world.transpose() * b.world) + rotationAngle(camera.transpose() * b.camera);
    b.world = world;
    b.camera = camera;
    if (change < 1e-8) break;  // 2e-6 degrees: far below any figure reported
  }
  return b;
}

double meanAngle(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Mat3& world, const Mat3& camera) {
  double s = 0;
  const std::size_t n = std::min(est.size(), gt.size());
  for (std::size_t i = 0; i < n; ++i) s += rotationAngle(gt[i].transpose() * world * est[i] * camera);
  return n ? s / static_cast<double>(n) : 0.0;
}

}  // namespace bench
