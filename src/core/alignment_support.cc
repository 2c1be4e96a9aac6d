#include "src/core/alignment_support.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <limits>

namespace bench {

AlignmentSupport alignmentSupport(const Eigen::Matrix3Xd& aligned, const Eigen::Matrix3Xd& gt, int dof, bool scaled, const std::string& name,
                                  RotationFrom rotation, const std::optional<Vec3>& fixed_axis) {
  AlignmentSupport s;
  s.poses = static_cast<std::size_t>(gt.cols());
  s.dof = dof;
  const double n = static_cast<double>(gt.cols());
  char b[512];
  if (n < kMinAlignPosesPerDof * dof) {
    std::snprintf(b, sizeof b,
                  "the %s alignment (%d degrees of freedom) was fitted to %zu poses: with fewer than %d it matches them almost whatever "
                  "the estimate was, so its errors measure the fit, not the estimate",
                  name.c_str(), dof, s.poses, static_cast<int>(std::ceil(kMinAlignPosesPerDof * dof)));
    s.partial_reason = b;
  }
  const double residual_dof = 3 * n - dof;
  if (residual_dof <= 0 || gt.cols() != aligned.cols()) return s;
  const double sse = (gt - aligned).squaredNorm();
  const double sigma = std::sqrt(sse / residual_dof);
  const Eigen::Vector3d mean = gt.rowwise().mean();
  const Eigen::Matrix3Xd d = gt.colwise() - mean;
  const Mat3 C = d * d.transpose() / n;
  if (scaled) {  // regression dilution of the scale: the poses' spread against their error
    const double spread2 = C.trace() / 3;
    s.scale_dilution = sigma == 0 ? 0.0 : sigma * sigma / (sigma * sigma + spread2);
    if (s.partial_reason.empty() && *s.scale_dilution > kMaxScaleDilution) {
      std::snprintf(b, sizeof b,
                    "the %zu poses the %s alignment was fitted to lie within a few times their error of each other (spread %.3g m "
                    "per axis, error %.3g m): its scale shrinks by %.1f %% towards them (regression dilution; at most %g %%), so the "
                    "fit absorbs the error it should measure",
                    s.poses, name.c_str(), std::sqrt(spread2), sigma, 100 * *s.scale_dilution, 100 * kMaxScaleDilution);
      s.partial_reason = b;
    }
  }
  if (rotation == RotationFrom::NotPositions) return s;
  // Least squares: the small turn w of the fit has information n (tr(C) I - C) / sigma^2, C the
  // positions' covariance, sigma^2 the residuals' variance per coordinate.
  const Mat3 M = C.trace() * Mat3::Identity() - C;
  double weakest = 0;  // the smallest information per pose and unit variance over the fitted directions
  if (rotation == RotationFrom::PositionsAboutZ) {
    weakest = M(2, 2);
  } else if (fixed_axis) {
    // The turn about the axis came from the orientations: the two directions across it.
    const Vec3 a = fixed_axis->normalized();
    const Vec3 u = a.unitOrthogonal(), v = a.cross(u);
    Eigen::Matrix2d P;
    P << u.dot(M * u), u.dot(M * v), v.dot(M * u), v.dot(M * v);
    weakest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues()[0];
  } else {
    weakest = Eigen::SelfAdjointEigenSolver<Mat3>(M).eigenvalues()[0];
  }
  const double sd = sigma == 0 ? 0.0 : weakest > 0 ? sigma / std::sqrt(n * weakest) : std::numeric_limits<double>::infinity();
  s.rotation_sd_deg = sd * 180.0 / M_PI;
  if (!(*s.rotation_sd_deg <= kMaxAlignRotationSdDeg)) {
    if (std::isfinite(*s.rotation_sd_deg))
      std::snprintf(b, sizeof b,
                    "the %zu poses the %s alignment was fitted to determine its rotation only to %.3g deg (standard deviation about "
                    "its worst axis, from the residuals and the spread of the positions: nearly collinear or clustered for their error): "
                    "the absolute rotation errors measure the alignment as much as the estimate (the position errors do not)",
                    s.poses, name.c_str(), *s.rotation_sd_deg);
    else
      std::snprintf(b, sizeof b, "the %zu poses the %s alignment was fitted to do not determine its rotation (they lie on a line or in one place)",
                    s.poses, name.c_str());
    s.rotation_warning = b;
  }
  return s;
}

}  // namespace bench
