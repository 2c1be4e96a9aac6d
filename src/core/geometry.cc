#include "src/core/geometry.h"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace bench {

std::string quaternionProblem(double qx, double qy, double qz, double qw) {
  if (!std::isfinite(qx) || !std::isfinite(qy) || !std::isfinite(qz) || !std::isfinite(qw)) return "quaternion is not finite";
  const double n = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (!(n >= 0.5 && n <= 2.0)) {
    char b[160];
    std::snprintf(b, sizeof b, "quaternion (%g %g %g %g) has norm %g: not a rotation (a unit quaternion has norm 1)", qx, qy, qz, qw, n);
    return b;
  }
  return "";
}

std::string rotationProblem(const Mat3& R) {
  if (!R.allFinite()) return "rotation is not finite";
  const double off = (R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-2 || !(R.determinant() > 0)) {
    char b[160];
    std::snprintf(b, sizeof b, "the 3x3 block is not a rotation (|R^T R - I| = %.3g, det = %.3g)", off, R.determinant());
    return b;
  }
  return "";
}

Pose poseFromQuaternion(const Vec3& t, double qx, double qy, double qz, double qw) {
  // Same arithmetic as the classic transformations.quaternion_matrix (q scaled by sqrt(2/n)).
  double q[4] = {qw, qx, qy, qz};
  const double n = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  Pose p = Pose::Identity();
  if (n > 1e-300) {
    const double f = std::sqrt(2.0 / n);
    for (double& v : q) v *= f;
    double o[4][4];
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) o[i][j] = q[i] * q[j];
    p(0, 0) = 1.0 - o[2][2] - o[3][3];
    p(0, 1) = o[1][2] - o[3][0];
    p(0, 2) = o[1][3] + o[2][0];
    p(1, 0) = o[1][2] + o[3][0];
    p(1, 1) = 1.0 - o[1][1] - o[3][3];
    p(1, 2) = o[2][3] - o[1][0];
    p(2, 0) = o[1][3] - o[2][0];
    p(2, 1) = o[2][3] + o[1][0];
    p(2, 2) = 1.0 - o[1][1] - o[2][2];
  }
  p.block<3, 1>(0, 3) = t;
  return p;
}

Pose makePose(const Mat3& R, const Vec3& t) {
  Pose p = Pose::Identity();
  p.block<3, 3>(0, 0) = R;
  p.block<3, 1>(0, 3) = t;
  return p;
}

Pose inverseRigid(const Pose& p) {
  const Mat3 rt = p.block<3, 3>(0, 0).transpose();
  return makePose(rt, -(rt * p.block<3, 1>(0, 3)));
}

Pose relativePose(const Pose& a, const Pose& b) { return inverseRigid(a) * b; }

Eigen::Vector4d quaternionFromRotation(const Mat3& m) {
  // Shepperd's choice of the largest of the diagonal and the trace, then normalised.
  const double tr = m.trace();
  double q[4];  // x y z w
  int choice = 3;
  double best = tr;
  for (int i = 0; i < 3; ++i)
    if (m(i, i) > best) {
      best = m(i, i);
      choice = i;
    }
  if (choice != 3) {
    const int i = choice, j = (i + 1) % 3, k = (j + 1) % 3;
    q[i] = 1.0 - tr + 2.0 * m(i, i);
    q[j] = m(j, i) + m(i, j);
    q[k] = m(k, i) + m(i, k);
    q[3] = m(k, j) - m(j, k);
  } else {
    q[0] = m(2, 1) - m(1, 2);
    q[1] = m(0, 2) - m(2, 0);
    q[2] = m(1, 0) - m(0, 1);
    q[3] = 1.0 + tr;
  }
  Eigen::Vector4d v(q[0], q[1], q[2], q[3]);
  v /= v.norm();
  if (v[3] < 0) v = -v;
  return v;
}

double rotationAngle(const Mat3& R) {
  const Eigen::Vector4d q = quaternionFromRotation(R);
  return 2.0 * std::atan2(q.head<3>().norm(), q[3]);
}

Vec3 yawPitchRoll(const Mat3& R) {
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double roll = std::atan2(R(2, 1), R(2, 2));
  return Vec3(yaw, pitch, roll);
}

Pose Sim3::apply(const Pose& p) const {
  Pose out = Pose::Identity();
  out.block<3, 3>(0, 0) = R * p.block<3, 3>(0, 0);
  out.block<3, 1>(0, 3) = R * (s * p.block<3, 1>(0, 3)) + t;
  return out;
}

Sim3 umeyamaAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale) {
  if (x.cols() != y.cols()) throw std::invalid_argument("umeyama: point sets differ in size");
  const Eigen::Index n = x.cols();
  if (n < 2) throw std::invalid_argument("umeyama: need at least 2 point pairs to align");
  const Vec3 mx = x.rowwise().mean();
  const Vec3 my = y.rowwise().mean();
  const Eigen::Matrix3Xd xc = x.colwise() - mx;
  const Eigen::Matrix3Xd yc = y.colwise() - my;
  const double sigma_x = xc.squaredNorm() / static_cast<double>(n);
  const double sigma_y = yc.squaredNorm() / static_cast<double>(n);
  // No spread (up to rounding, relative to where the points are): no rotation or scale is defined.
  if (!(sigma_y > 1e-20 * std::max(1.0, my.squaredNorm())))
    throw std::invalid_argument("the ground-truth positions are all in one place: the alignment is undefined");
  if (with_scale && !(sigma_x > 1e-20 * std::max(1.0, mx.squaredNorm())))
    throw std::invalid_argument("the estimated positions are all in one place: the scale of a sim3 alignment is undefined");
  const Mat3 cov = (yc * xc.transpose()) / static_cast<double>(n);
  Eigen::JacobiSVD<Mat3> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 S = Mat3::Identity();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) S(2, 2) = -1.0;
  Sim3 out;
  out.R = svd.matrixU() * S * svd.matrixV().transpose();
  if (with_scale) {
    out.s = (svd.singularValues().asDiagonal() * S).trace() / sigma_x;
  }
  out.t = my - out.s * (out.R * mx);
  return out;
}

Sim3 yawAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale) {
  if (x.cols() != y.cols()) throw std::invalid_argument("alignment: point sets differ in size");
  if (x.cols() < 2) throw std::invalid_argument("alignment: need at least 2 point pairs");
  const Eigen::Matrix3Xd xc = x.colwise() - Vec3(x.rowwise().mean());
  const Eigen::Matrix3Xd yc = y.colwise() - Vec3(y.rowwise().mean());
  const Mat3 C = xc * yc.transpose();
  // trace(Rz(t) C) = cos t (C00 + C11) + sin t (C01 - C10) + C22.
  const double theta = std::atan2(C(0, 1) - C(1, 0), C(0, 0) + C(1, 1));
  return alignmentWithRotation(x, y, Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix(), with_scale);
}

Sim3 alignmentWithRotation(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const Mat3& R, bool with_scale) {
  if (x.cols() != y.cols()) throw std::invalid_argument("alignment: point sets differ in size");
  if (x.cols() < 1) throw std::invalid_argument("alignment: no point pairs");
  const Vec3 mx = x.rowwise().mean();
  const Vec3 my = y.rowwise().mean();
  const Eigen::Matrix3Xd xc = x.colwise() - mx;
  const Eigen::Matrix3Xd yc = y.colwise() - my;
  Sim3 out;
  out.R = R;
  if (with_scale) {
    const double sxx = xc.squaredNorm();
    if (!(sxx > 1e-20 * std::max(1.0, mx.squaredNorm()) * static_cast<double>(x.cols())))
      throw std::invalid_argument("the estimated positions are all in one place: the scale of a sim3 alignment is undefined");
    // d/ds sum |s R xc - yc|^2 = 0; a negative scale (an estimate pointing backwards) is no alignment.
    out.s = std::max(0.0, (yc.cwiseProduct(R * xc)).sum() / sxx);
    if (!(out.s > 0))
      throw std::invalid_argument("the estimate moves against the ground truth under the fitted rotation: no positive scale aligns them");
  }
  out.t = my - out.s * (R * mx);
  return out;
}

std::optional<Vec3> collinearAxis(const Eigen::Matrix3Xd& y, double ratio) {
  if (y.cols() < 2) return std::nullopt;
  const Eigen::Matrix3Xd yc = y.colwise() - Vec3(y.rowwise().mean());
  Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(yc, Eigen::ComputeFullU);
  const Vec3 sv = svd.singularValues();
  if (!(sv[0] > 0) || sv[1] > ratio * sv[0]) return std::nullopt;
  return Vec3(svd.matrixU().col(0));
}

Mat3 axisRotation(const Vec3& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

double rotationAboutAxis(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Vec3& axis) {
  // Rot(a, t) = I + sin t K + (1 - cos t) K^2, so sum trace(Rot N) with N = sum est_i gt_i^T is
  // c + sin t trace(K N) - cos t trace(K^2 N): largest at t = atan2(trace(K N), -trace(K^2 N)).
  const Vec3 a = axis.normalized();
  Mat3 K;
  K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  Mat3 N = Mat3::Zero();
  for (std::size_t i = 0; i < est.size() && i < gt.size(); ++i) N += est[i] * gt[i].transpose();
  return std::atan2((K * N).trace(), -(K * K * N).trace());
}

}  // namespace bench
