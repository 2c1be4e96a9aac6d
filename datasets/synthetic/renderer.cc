#include "datasets/synthetic/renderer.h"

#include <cmath>
#include <limits>

namespace bench {

RenderedView renderView(const QuadScene& scene, const Intrinsics& K, const Pose& T) {
  RenderedView v;
  v.color.create(K.height, K.width, CV_8UC3);
  v.depth.create(K.height, K.width, CV_32F);
  const Mat3 R = T.block<3, 3>(0, 0);
  const Vec3 c = T.block<3, 1>(0, 3);
  struct Prepared {
    Vec3 o, n, eu, ev;
    double lu, lv;
    std::size_t index;  // in scene.quads
    // A triangle: its edges and their Gram matrix's inverse, for the coordinates of a hit.
    bool triangle = false;
    Vec3 u = Vec3::Zero(), v = Vec3::Zero();
    double inv_uu = 0, inv_uv = 0, inv_vv = 0;
  };
  // Only the quads some pixel's ray can hit: a quad wholly behind one of the view's four side
  // planes (a pixel's margin outside the image) or behind the camera is left out, and so, in a
  // one-sided scene, is a quad seen from behind. None of these can be the nearest hit, so the
  // image is the same as with every quad, only sooner.
  const Mat3 Rt = R.transpose();
  const double x0 = (-1.5 - K.cx) / K.fx, x1 = (K.width + 0.5 - K.cx) / K.fx;
  const double y0 = (-1.5 - K.cy) / K.fy, y1 = (K.height + 0.5 - K.cy) / K.fy;
  std::vector<Prepared> qs;
  for (std::size_t k = 0; k < scene.quads.size(); ++k) {
    const Quad& q = scene.quads[k];
    const Vec3 n = q.axis_u.cross(q.axis_v).normalized();
    if (scene.one_sided && n.dot(c - q.origin) <= 0) continue;
    bool out[5] = {true, true, true, true, true};  // left, right, top, bottom, behind
    for (const Vec3& corner : {q.origin, Vec3(q.origin + q.axis_u), Vec3(q.origin + q.axis_u + q.axis_v), Vec3(q.origin + q.axis_v)}) {
      const Vec3 p = Rt * (corner - c);
      out[0] = out[0] && p.x() < x0 * p.z();
      out[1] = out[1] && p.x() > x1 * p.z();
      out[2] = out[2] && p.y() < y0 * p.z();
      out[3] = out[3] && p.y() > y1 * p.z();
      out[4] = out[4] && p.z() <= 1e-6;
    }
    if (out[0] || out[1] || out[2] || out[3] || out[4]) continue;
    qs.push_back(
        {q.origin, n, q.axis_u.normalized(), q.axis_v.normalized(), q.axis_u.norm(), q.axis_v.norm(), k, false, Vec3::Zero(), Vec3::Zero(), 0, 0, 0});
    if (q.triangle) {
      Prepared& t = qs.back();
      t.triangle = true;
      t.u = q.axis_u;
      t.v = q.axis_v;
      const double uu = q.axis_u.dot(q.axis_u), uv = q.axis_u.dot(q.axis_v), vv = q.axis_v.dot(q.axis_v), det = uu * vv - uv * uv;
      t.inv_uu = vv / det;
      t.inv_uv = -uv / det;
      t.inv_vv = uu / det;
    }
  }
  const double fmean = 0.5 * (K.fx + K.fy);
  for (int y = 0; y < K.height; ++y) {
    cv::Vec3b* crow = v.color.ptr<cv::Vec3b>(y);
    float* drow = v.depth.ptr<float>(y);
    for (int x = 0; x < K.width; ++x) {
      // Camera ray with unit z, so the ray parameter is the z-depth.
      const Vec3 dc((x - K.cx) / K.fx, (y - K.cy) / K.fy, 1.0);
      const Vec3 d = R * dc;
      double best = std::numeric_limits<double>::infinity();
      int hit = -1;
      double hu = 0, hv = 0;
      for (std::size_t k = 0; k < qs.size(); ++k) {
        const Prepared& q = qs[k];
        const double den = q.n.dot(d);
        if (std::abs(den) < 1e-12) continue;
        const double t = q.n.dot(q.o - c) / den;
        if (t <= 1e-6 || t >= best) continue;
        const Vec3 p = c + t * d - q.o;
        if (q.triangle) {  // p = a u + b v with a, b >= 0 and a + b <= 1
          const double pu = p.dot(q.u), pv = p.dot(q.v);
          const double a = q.inv_uu * pu + q.inv_uv * pv, b = q.inv_uv * pu + q.inv_vv * pv;
          if (a < 0 || b < 0 || a + b > 1) continue;
        }
        const double u = p.dot(q.eu), w = p.dot(q.ev);
        if (!q.triangle && (u < 0 || u > q.lu || w < 0 || w > q.lv)) continue;
        best = t;
        hit = static_cast<int>(k);
        hu = u;
        hv = w;
      }
      if (hit < 0) {
        crow[x] = cv::Vec3b(0, 0, 0);
        drow[x] = 0.0f;
        continue;
      }
      // Pixel footprint on the surface: distance / focal, stretched by the grazing angle.
      const double cosang = std::max(0.15, std::abs(qs[static_cast<std::size_t>(hit)].n.dot(d.normalized())));
      const double footprint = best * dc.norm() / fmean / cosang;
      const Quad& q = scene.quads[qs[static_cast<std::size_t>(hit)].index];
      // Texture coordinates anchored in the world so adjacent quads of a wall continue.
      // (A triangle's edges need not meet at right angles: its hit point is the ray's.)
      const Vec3 pw = qs[static_cast<std::size_t>(hit)].triangle
                          ? Vec3(c + best * d)
                          : Vec3(q.origin + hu * qs[static_cast<std::size_t>(hit)].eu + hv * qs[static_cast<std::size_t>(hit)].ev);
      const Vec3& n = qs[static_cast<std::size_t>(hit)].n;
      double tu, tv;
      if (std::abs(n.z()) > 0.5) {
        tu = pw.x();
        tv = pw.y();
      } else if (std::abs(n.y()) > 0.5) {
        tu = pw.x();
        tv = pw.z();
      } else {
        tu = pw.y();
        tv = pw.z();
      }
      // Parallel planes of one material (the jambs of different doors) must not look alike:
      // shift the texture by the plane's offset along its normal.
      const double plane = n.dot(q.origin);
      tu += 7.31 * plane + q.texture_u;
      tv += 3.17 * plane + q.texture_v;
      const Vec3 col = shade(scene.materials[static_cast<std::size_t>(q.material)], tu, tv, footprint);
      crow[x] = cv::Vec3b(static_cast<uchar>(std::lround(col[2] * 255)), static_cast<uchar>(std::lround(col[1] * 255)),
                          static_cast<uchar>(std::lround(col[0] * 255)));
      drow[x] = static_cast<float>(best);
    }
  }
  return v;
}

}  // namespace bench
