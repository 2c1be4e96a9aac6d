#include "src/rgbd/depth_alignment.h"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace bench {
namespace {

Mat3 skew(const Vec3& v) {
  Mat3 S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// In the scalar of the caller: float in the depth samples' inner loop, double for the keypoints.
template <class T>
T huberWeight(T r_over_sigma, T k) {
  const T a = std::abs(r_over_sigma);
  return a <= k ? T(1) : k / a;
}

}  // namespace

DepthSurface makeDepthSurface(const cv::Mat& d, const Intrinsics& K, double min_depth, double max_depth, const DepthAlignOptions& o) {
  DepthSurface s;
  if (d.empty() || !o.enabled) return s;
  s.cols = d.cols / 2;
  s.rows = d.rows / 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::Vector3f none(nan, nan, nan);
  s.points.assign(static_cast<std::size_t>(s.cols * s.rows), none);
  s.normals = s.points;
  const double hfx = K.fx / 2, hfy = K.fy / 2, hcx = K.cx / 2, hcy = K.cy / 2;
  auto at = [&](int u, int v) -> Eigen::Vector3f& { return s.points[static_cast<std::size_t>(v * s.cols + u)]; };
  for (int v = 0; v < s.rows; ++v)
    for (int u = 0; u < s.cols; ++u) {
      const float z = d.at<float>(2 * v, 2 * u);
      if (z >= min_depth && z <= max_depth)
        at(u, v) = Eigen::Vector3f(static_cast<float>((u - hcx) / hfx) * z, static_cast<float>((v - hcy) / hfy) * z, z);
    }
  const float edge = static_cast<float>(o.max_diff);
  for (int v = 1; v + 1 < s.rows; ++v)
    for (int u = 1; u + 1 < s.cols; ++u) {
      const Eigen::Vector3f &l = at(u - 1, v), &r = at(u + 1, v), &up = at(u, v - 1), &dn = at(u, v + 1), &c = at(u, v);
      if (!(c.allFinite() && l.allFinite() && r.allFinite() && up.allFinite() && dn.allFinite())) continue;
      if (std::abs(r.z() - l.z()) > edge || std::abs(dn.z() - up.z()) > edge) continue;  // a depth edge: no surface normal
      const Eigen::Vector3f n = (r - l).cross(dn - up);
      if (n.norm() > 0) s.normals[static_cast<std::size_t>(v * s.cols + u)] = n.normalized();
    }
  for (int v = 0; v < s.rows; v += o.step)
    for (int u = 0; u < s.cols; u += o.step)
      if (at(u, v).allFinite()) s.samples.push_back(at(u, v));
  return s;
}

DepthAlignResult alignWithDepth(const DepthSurface& ref, const DepthSurface& cur, const Intrinsics& K, const Pose& T0,
                                const std::vector<Vec3>& points, const std::vector<Eigen::Vector2d>& pixels, const DepthAlignOptions& o) {
  DepthAlignResult res;
  res.T_cur_ref = T0;
  if (ref.samples.empty() || cur.points.empty()) return res;
  const double hfx = K.fx / 2, hfy = K.fy / 2, hcx = K.cx / 2, hcy = K.cy / 2;  // pixel (u, v) of the half map is (2u, 2v)
  const double k = 2.0;                                                         // Huber scale, in sigmas
  Mat3 R = T0.block<3, 3>(0, 0);
  Vec3 t = T0.block<3, 1>(0, 3);
  for (int it = 0; it < o.iterations; ++it) {
    // The depth samples' normal equations, upper triangle by hand (the inner loop of the run:
    // about 17,000 samples a step on a 7-Scenes frame), geometry in float, sums in double.
    double Hs[21] = {}, gs[6] = {};
    int n = 0;
    const Eigen::Matrix3f Rf = R.cast<float>();
    const Eigen::Vector3f tf = t.cast<float>();
    const float fx = static_cast<float>(hfx), fy = static_cast<float>(hfy);
    const float cx = static_cast<float>(hcx) + 0.5f, cy = static_cast<float>(hcy) + 0.5f;  // + 0.5: the nearest pixel by truncation
    const float max_diff = static_cast<float>(o.max_diff), depth_sigma = static_cast<float>(o.depth_sigma), huber = static_cast<float>(k);
    for (const Eigen::Vector3f& s : ref.samples) {
      const Eigen::Vector3f P = Rf * s + tf;
      if (P.z() <= 0) continue;
      const float iz = 1.0f / P.z(), fu = fx * P.x() * iz + cx, fv = fy * P.y() * iz + cy;
      if (!(fu >= 0 && fv >= 0)) continue;
      const int u = static_cast<int>(fu), v = static_cast<int>(fv);
      if (u >= cur.cols || v >= cur.rows) continue;
      const std::size_t c = static_cast<std::size_t>(v * cur.cols + u);
      const Eigen::Vector3f& nrm = cur.normals[c];
      if (!nrm.allFinite()) continue;
      const Eigen::Vector3f& Q = cur.points[c];
      const float r = nrm.dot(P - Q);
      if (std::abs(r) > max_diff || std::abs(Q.z() - P.z()) > max_diff) continue;
      const float sigma = std::max(1e-4f, depth_sigma * P.z() * P.z());
      const double w = huberWeight(r / sigma, huber) / (sigma * sigma);
      const Eigen::Vector3f m = P.cross(nrm);
      const double J[6] = {nrm.x(), nrm.y(), nrm.z(), m.x(), m.y(), m.z()};
      for (int i = 0, q = 0; i < 6; ++i) {
        const double wi = w * J[i];
        gs[i] += wi * r;
        for (int j = i; j < 6; ++j) Hs[q++] += wi * J[j];
      }
      ++n;
    }
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Eigen::Matrix<double, 6, 1> g;
    for (int i = 0, q = 0; i < 6; ++i) {
      g(i) = gs[i];
      for (int j = i; j < 6; ++j) H(i, j) = Hs[q++];
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const Vec3 P = R * points[i] + t;
      if (P.z() <= 0) continue;
      const Eigen::Vector2d e = K.project(P) - pixels[i];
      Eigen::Matrix<double, 2, 3> Jp;
      Jp << K.fx / P.z(), 0, -K.fx * P.x() / (P.z() * P.z()), 0, K.fy / P.z(), -K.fy * P.y() / (P.z() * P.z());
      Eigen::Matrix<double, 3, 6> dP;
      dP << Mat3::Identity(), -skew(P);
      const Eigen::Matrix<double, 2, 6> J = Jp * dP;
      const double w = huberWeight(e.norm() / o.pixel_sigma, k) / (o.pixel_sigma * o.pixel_sigma);
      H.selfadjointView<Eigen::Upper>().rankUpdate(J.transpose(), w);
      g += w * J.transpose() * e;
    }
    res.associations = n;
    if (n < 100) return res;  // too little surface seen by both: the start is kept
    const Eigen::Matrix<double, 6, 1> dx = -H.selfadjointView<Eigen::Upper>().ldlt().solve(g);
    if (!dx.allFinite()) return res;
    const Vec3 w = dx.tail<3>();
    const Mat3 dR = w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() : Mat3::Identity();
    R = dR * R;
    t = dR * t + dx.head<3>();
    res.iterations = it + 1;
    if (dx.head<3>().norm() < 1e-5 && w.norm() < 1e-5) break;  // 0.01 mm, 0.0006 deg
  }
  // Still near the start: the refinement corrects a keypoint pose, it does not replace it.
  const Pose T = makePose(R, t), d = relativePose(T0, T);
  if (!(d.block<3, 1>(0, 3).norm() < 3 * o.max_diff) || !T.allFinite()) return res;
  res.T_cur_ref = T;
  res.ok = true;
  return res;
}

}  // namespace bench
