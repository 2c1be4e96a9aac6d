#include "src/features/patch_refine.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace bench {
namespace {

// Bilinear sample of a CV_32F image at (x, y), which must lie in [0, cols - 1) x [0, rows - 1).
float sample(const cv::Mat& m, double x, double y) {
  const int x0 = static_cast<int>(x), y0 = static_cast<int>(y);
  const float fx = static_cast<float>(x - x0), fy = static_cast<float>(y - y0);
  const float* r0 = m.ptr<float>(y0) + x0;
  const float* r1 = m.ptr<float>(y0 + 1) + x0;
  return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

bool inside(const cv::Mat& m, double x, double y) { return x >= 0 && y >= 0 && x < m.cols - 1 && y < m.rows - 1; }

// The pyramid level whose pixels are no larger than `spacing` level-0 pixels.
int levelFor(const ImagePyramid& p, double spacing) {
  const int l = spacing > 1 ? static_cast<int>(std::floor(std::log2(spacing))) : 0;
  return std::clamp(l, 0, static_cast<int>(p.levels.size()) - 1);
}

// The window's weights and the samples' offsets (in sample steps), the same for every patch.
struct Grid {
  int h, n;
  std::vector<double> w, i, j;
  double sw = 0;
  explicit Grid(int half) : h(std::max(1, half)), n((2 * h + 1) * (2 * h + 1)) {
    const double wsig = 0.6 * h;
    for (int y = -h; y <= h; ++y)
      for (int x = -h; x <= h; ++x) {
        w.push_back(std::exp(-(x * x + y * y) / (2 * wsig * wsig)));
        i.push_back(x);
        j.push_back(y);
        sw += w.back();
      }
  }
};

}  // namespace

const char* PatchRefineResult::name(Why w) {
  static const char* const names[kWhys] = {"ok", "outside", "flat", "diverged", "not_converged", "uncorrelated", "too_far", "warped"};
  return names[static_cast<int>(w)];
}

ImagePyramid buildImagePyramid(const cv::Mat& gray, int levels) {
  ImagePyramid p;
  cv::Mat f;
  gray.convertTo(f, CV_32F);
  for (int l = 0; l < std::max(1, levels); ++l) {
    if (l > 0) {
      if (f.cols < 16 || f.rows < 16) break;
      cv::Mat down;
      cv::pyrDown(f, down);  // level l's pixel i is level l-1's pixel 2i: x_l = x_0 / 2^l
      f = down;
    }
    cv::Mat gx, gy;
    cv::Sobel(f, gx, CV_32F, 1, 0, 3, 1.0 / 8);
    cv::Sobel(f, gy, CV_32F, 0, 1, 3, 1.0 / 8);
    p.levels.push_back(f);
    p.gx.push_back(gx);
    p.gy.push_back(gy);
  }
  return p;
}

ReferencePatch sampleReference(const ImagePyramid& ref, const PatchKeypoint& reference, const PatchRefineOptions& o) {
  ReferencePatch r;
  r.why = PatchRefineResult::Why::Flat;
  if (ref.levels.empty() || !(reference.scale > 0)) return r;
  const Grid grid(o.half);
  r.spacing = std::max(0.5, o.extent * reference.scale / grid.h);
  r.scale = reference.scale;
  r.angle = reference.angle;
  const int l = levelFor(ref, r.spacing);
  const double s = std::ldexp(1.0, -l);
  const cv::Mat& L = ref.levels[static_cast<std::size_t>(l)];
  r.T.resize(static_cast<std::size_t>(grid.n));
  double sm = 0, sq = 0;
  for (std::size_t k = 0; k < r.T.size(); ++k) {
    const double x = (reference.x + grid.i[k] * r.spacing) * s, y = (reference.y + grid.j[k] * r.spacing) * s;
    if (!inside(L, x, y)) {
      r.why = PatchRefineResult::Why::Outside;
      return r;
    }
    r.T[k] = sample(L, x, y);
    sm += grid.w[k] * r.T[k];
    sq += grid.w[k] * r.T[k] * r.T[k];
  }
  const double mean = sm / grid.sw, var = sq / grid.sw - mean * mean;
  if (!(var > 1e-6)) return r;  // a flat patch: nothing to align
  const double sd = std::sqrt(var);
  for (float& t : r.T) t = static_cast<float>((t - mean) / sd);
  r.ok = true;
  r.why = PatchRefineResult::Why::Ok;
  return r;
}

PatchRefineResult refineToReference(const ImagePyramid& ref, const PatchKeypoint& reference, const ImagePyramid& tgt, const PatchKeypoint& target,
                                    const PatchRefineOptions& o) {
  const ReferencePatch r = sampleReference(ref, reference, o);
  if (!r.ok) {
    PatchRefineResult res;
    res.why = r.why;
    return res;
  }
  return refineToPatch(r, tgt, target, o);
}

PatchRefineResult refineToPatch(const ReferencePatch& reference, const ImagePyramid& tgt, const PatchKeypoint& target, const PatchRefineOptions& o) {
  using Why = PatchRefineResult::Why;
  PatchRefineResult res;
  auto fail = [&res](Why why) {
    res.why = why;
    return res;
  };
  const Grid grid(o.half);
  if (!reference.ok || tgt.levels.empty() || !(target.scale > 0) || reference.T.size() != static_cast<std::size_t>(grid.n)) return fail(Why::Flat);
  const std::size_t n = reference.T.size();
  const double d = reference.spacing, ratio = target.scale / reference.scale, sw = grid.sw;
  const int lt = levelFor(tgt, d * ratio);
  const double st = std::ldexp(1.0, -lt);
  const std::vector<float>& T = reference.T;
  const std::vector<double>& w = grid.w;
  std::vector<double> ux(n), uy(n);
  for (std::size_t k = 0; k < n; ++k) {
    ux[k] = grid.i[k] * d;
    uy[k] = grid.j[k] * d;
  }

  // The warp u -> t + A u (level-0 pixels of the target), the target's gain and bias.
  const double dth = target.angle - reference.angle;
  double a11 = ratio * std::cos(dth), a12 = -ratio * std::sin(dth), a21 = ratio * std::sin(dth), a22 = ratio * std::cos(dth);
  double tx = target.x, ty = target.y, g = 1, b = 0;
  const cv::Mat &L = tgt.levels[static_cast<std::size_t>(lt)], &Gx = tgt.gx[static_cast<std::size_t>(lt)], &Gy = tgt.gy[static_cast<std::size_t>(lt)];
  std::vector<double> I(static_cast<std::size_t>(n));
  bool converged = false;
  for (int it = 0; it <= o.iterations; ++it) {
    cv::Matx<double, 8, 8> H = cv::Matx<double, 8, 8>::zeros();
    cv::Vec<double, 8> r8 = cv::Vec<double, 8>::all(0);
    for (std::size_t k = 0; k < n; ++k) {
      const double x = (tx + a11 * ux[k] + a12 * uy[k]) * st, y = (ty + a21 * ux[k] + a22 * uy[k]) * st;
      if (!inside(L, x, y)) return fail(Why::Outside);
      I[k] = sample(L, x, y);
      if (it == 0) continue;
      const double gx = g * sample(Gx, x, y) * st, gy = g * sample(Gy, x, y) * st;  // per level-0 pixel
      const double J[8] = {gx, gy, gx * ux[k], gx * uy[k], gy * ux[k], gy * uy[k], I[k], 1.0};
      const double e = g * I[k] + b - T[k];
      for (int p = 0; p < 8; ++p) {
        r8[p] += w[k] * J[p] * e;
        for (int q = p; q < 8; ++q) H(p, q) += w[k] * J[p] * J[q];
      }
    }
    if (it == 0) {  // the gain and bias that normalise the target's first patch
      double m = 0, s = 0;
      for (std::size_t k = 0; k < n; ++k) {
        m += w[k] * I[k];
        s += w[k] * I[k] * I[k];
      }
      m /= sw;
      const double v = s / sw - m * m;
      if (!(v > 1e-6)) return fail(Why::Flat);
      g = 1 / std::sqrt(v);
      b = -m * g;
      continue;
    }
    for (int p = 0; p < 8; ++p) {
      for (int q = 0; q < p; ++q) H(p, q) = H(q, p);
      H(p, p) *= 1 + 1e-6;
    }
    cv::Vec<double, 8> step;
    if (!cv::solve(H, -r8, step, cv::DECOMP_CHOLESKY)) return fail(Why::Diverged);
    tx += step[0];
    ty += step[1];
    a11 += step[2];
    a12 += step[3];
    a21 += step[4];
    a22 += step[5];
    g += step[6];
    b += step[7];
    // Only the position is wanted: the warp's shape is a means to it.
    if (std::hypot(step[0], step[1]) < o.tolerance) {
      converged = true;
      break;
    }
  }
  if (!converged) return fail(Why::NotConverged);
  // The final patch's correlation with the reference (both weighted).
  double m = 0, s = 0, c = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double x = (tx + a11 * ux[k] + a12 * uy[k]) * st, y = (ty + a21 * ux[k] + a22 * uy[k]) * st;
    if (!inside(L, x, y)) return fail(Why::Outside);
    I[k] = sample(L, x, y);
    m += w[k] * I[k];
    s += w[k] * I[k] * I[k];
    c += w[k] * I[k] * T[k];
  }
  m /= sw;
  const double v = s / sw - m * m;
  if (!(v > 1e-6)) return fail(Why::Flat);
  res.ncc = (c / sw) / std::sqrt(v);  // T has zero mean and unit deviation
  const double det = a11 * a22 - a12 * a21;
  const double scale_change = det > 0 ? std::sqrt(det) / ratio : 0;
  const double shift = std::hypot(tx - target.x, ty - target.y);
  res.x = tx;
  res.y = ty;
  if (res.ncc < o.min_ncc) return fail(Why::Uncorrelated);
  if (shift > std::max(1.5, o.max_shift * target.scale)) return fail(Why::TooFar);
  if (!(scale_change > 0.67 && scale_change < 1.5)) return fail(Why::Warped);
  res.ok = true;
  return res;
}

}  // namespace bench
