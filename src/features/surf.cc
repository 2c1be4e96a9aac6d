#include "src/features/surf.h"

#include <limits>

#include "src/util/option_table.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "src/util/parallel.h"

namespace bench {
namespace {

// Sum of the pixels in rows [r0, r1) and columns [c0, c1), clipped to the image.
struct Integral {
  const cv::Mat& I;
  int h, w;
  explicit Integral(const cv::Mat& ii) : I(ii), h(ii.rows - 1), w(ii.cols - 1) {}
  inline double box(int r0, int c0, int r1, int c1) const {
    r0 = std::clamp(r0, 0, h);
    r1 = std::clamp(r1, 0, h);
    c0 = std::clamp(c0, 0, w);
    c1 = std::clamp(c1, 0, w);
    if (r1 <= r0 || c1 <= c0) return 0.0;
    const int* a = I.ptr<int>(r0);
    const int* b = I.ptr<int>(r1);
    return static_cast<double>(b[c1] - b[c0] - a[c1] + a[c0]);
  }
  // The same without clipping, for boxes known to lie inside the image.
  inline double boxIn(int r0, int c0, int r1, int c1) const {
    const int* a = I.ptr<int>(r0);
    const int* b = I.ptr<int>(r1);
    return static_cast<double>(b[c1] - b[c0] - a[c1] + a[c0]);
  }
  // Haar wavelet responses of side 2*half centred at (y, x): right minus left, bottom minus top.
  inline double haarX(int y, int x, int half) const { return box(y - half, x, y + half, x + half) - box(y - half, x - half, y + half, x); }
  inline double haarY(int y, int x, int half) const { return box(y, x - half, y + half, x + half) - box(y - half, x - half, y, x + half); }
  // Both at once: the same values (whole numbers, exact in a double), from the eight integral
  // values around (y, x) when the wavelet lies inside the image, else from the clipped boxes.
  inline void haarXY(int y, int x, int half, double& hx, double& hy) const {
    if (y - half < 0 || x - half < 0 || y + half > h || x + half > w) {
      hx = haarX(y, x, half);
      hy = haarY(y, x, half);
      return;
    }
    const int* t = I.ptr<int>(y - half);
    const int* m = I.ptr<int>(y);
    const int* b = I.ptr<int>(y + half);
    const int l = x - half, r = x + half;
    const long long right = static_cast<long long>(b[r]) - b[x] - t[r] + t[x], left = static_cast<long long>(b[x]) - b[l] - t[x] + t[l];
    const long long bottom = static_cast<long long>(b[r]) - b[l] - m[r] + m[l], top = static_cast<long long>(m[r]) - m[l] - t[r] + t[l];
    hx = static_cast<double>(right - left);
    hy = static_cast<double>(bottom - top);
  }
};

struct Layer {
  int size = 0;  // filter side L
  int step = 1;  // sampling step (pixels)
  int rows = 0, cols = 0;
  int margin = 0;  // samples within this many of the border are invalid
  std::vector<float> det;
  std::vector<signed char> lap;
  float at(int r, int c) const { return det[static_cast<std::size_t>(r) * cols + c]; }
};

void computeLayer(const Integral& I, Layer& L, int threads) {
  const int l = L.size / 3, half = (L.size - 1) / 2;
  const double inv_area = 1.0 / (static_cast<double>(L.size) * L.size);
  L.rows = (I.h + L.step - 1) / L.step;
  L.cols = (I.w + L.step - 1) / L.step;
  L.margin = (half + L.step) / L.step;
  L.det.assign(static_cast<std::size_t>(L.rows) * L.cols, 0.0f);
  L.lap.assign(static_cast<std::size_t>(L.rows) * L.cols, 0);
  parallelFor(static_cast<std::size_t>(L.rows), threads, [&](std::size_t rb, std::size_t re) {
    for (int r = static_cast<int>(rb); r < static_cast<int>(re); ++r) {
      const int y = r * L.step;
      if (y - half < 0 || y + half >= I.h) continue;
      for (int c = 0; c < L.cols; ++c) {
        const int x = c * L.step;
        if (x - half < 0 || x + half >= I.w) continue;
        // Dyy: a (2l-1)-wide, L-tall box with the middle third weighted -2 (so -3 on top of +1).
        // The filter lies inside the image here (checked above): no clipping needed.
        const double dyy = I.boxIn(y - half, x - l + 1, y + half + 1, x + l) - 3.0 * I.boxIn(y - l / 2, x - l + 1, y + l / 2 + 1, x + l);
        const double dxx = I.boxIn(y - l + 1, x - half, y + l, x + half + 1) - 3.0 * I.boxIn(y - l + 1, x - l / 2, y + l, x + l / 2 + 1);
        const double dxy = I.boxIn(y - l, x - l, y, x) + I.boxIn(y + 1, x + 1, y + l + 1, x + l + 1) - I.boxIn(y - l, x + 1, y, x + l + 1) -
                           I.boxIn(y + 1, x - l, y + l + 1, x);
        const double Dxx = dxx * inv_area, Dyy = dyy * inv_area, Dxy = dxy * inv_area;
        const std::size_t k = static_cast<std::size_t>(r) * L.cols + c;
        L.det[k] = static_cast<float>(Dxx * Dyy - 0.81 * Dxy * Dxy);
        L.lap[k] = (Dxx + Dyy) >= 0 ? 1 : -1;
      }
    }
  });
}

bool isMax(const Layer& b, const Layer& m, const Layer& t, int r, int c) {
  const float v = m.at(r, c);
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      if (b.at(r + dr, c + dc) >= v || t.at(r + dr, c + dc) >= v) return false;
      if ((dr || dc) && m.at(r + dr, c + dc) >= v) return false;
    }
  return true;
}

// Quadratic fit around (r, c, middle layer): offset in (col, row, layer) units; false if singular.
bool interpolate(const Layer& b, const Layer& m, const Layer& t, int r, int c, double off[3]) {
  const double v = m.at(r, c);
  const double dx = (m.at(r, c + 1) - m.at(r, c - 1)) / 2.0;
  const double dy = (m.at(r + 1, c) - m.at(r - 1, c)) / 2.0;
  const double ds = (t.at(r, c) - b.at(r, c)) / 2.0;
  const double dxx = m.at(r, c + 1) + m.at(r, c - 1) - 2 * v;
  const double dyy = m.at(r + 1, c) + m.at(r - 1, c) - 2 * v;
  const double dss = t.at(r, c) + b.at(r, c) - 2 * v;
  const double dxy = (m.at(r + 1, c + 1) - m.at(r + 1, c - 1) - m.at(r - 1, c + 1) + m.at(r - 1, c - 1)) / 4.0;
  const double dxs = (t.at(r, c + 1) - t.at(r, c - 1) - b.at(r, c + 1) + b.at(r, c - 1)) / 4.0;
  const double dys = (t.at(r + 1, c) - t.at(r - 1, c) - b.at(r + 1, c) + b.at(r - 1, c)) / 4.0;
  cv::Matx33d H(dxx, dxy, dxs, dxy, dyy, dys, dxs, dys, dss);
  cv::Vec3d g(dx, dy, ds), x;
  if (!cv::solve(H, -g, x, cv::DECOMP_LU)) return false;
  off[0] = x[0];
  off[1] = x[1];
  off[2] = x[2];
  return true;
}

// Gaussian weights of the orientation samples (sigma = 2.5 s at offsets (i s, j s)) and of the
// descriptor samples (sigma = 3.3 s at ((a - 9.5) s, (b - 9.5) s)): independent of the scale s.
struct Weights {
  double ori[13][13];
  double desc[20][20];
  Weights() {
    for (int i = -6; i <= 6; ++i)
      for (int j = -6; j <= 6; ++j) ori[i + 6][j + 6] = std::exp(-(i * i + j * j) / (2 * 2.5 * 2.5));
    for (int a = 0; a < 20; ++a)
      for (int b = 0; b < 20; ++b) desc[a][b] = std::exp(-((a - 9.5) * (a - 9.5) + (b - 9.5) * (b - 9.5)) / (2 * 3.3 * 3.3));
  }
};
const Weights& weights() {
  static const Weights w;
  return w;
}

float orientation(const Integral& I, const SurfKeypoint& k) {
  const float s = k.scale;
  const int half = std::max(1, static_cast<int>(std::lround(2.0f * s)));  // wavelet side 4s
  // Haar responses in a circle of radius 6s, summed into 72 sectors of 5 degrees; the dominant
  // orientation is the longest sum over a sliding window of pi/3 (12 sectors).
  constexpr int kBins = 72, kWindow = 12;
  double bx[kBins] = {0}, by[kBins] = {0};
  const Weights& W = weights();
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      if (i * i + j * j >= 36) continue;
      const int x = static_cast<int>(std::lround(k.x + i * s)), y = static_cast<int>(std::lround(k.y + j * s));
      const double g = W.ori[i + 6][j + 6];
      double hx, hy;
      I.haarXY(y, x, half, hx, hy);
      const double dx = g * hx, dy = g * hy;
      if (dx == 0 && dy == 0) continue;
      double a = std::atan2(dy, dx);
      if (a < 0) a += 2 * M_PI;
      const int bin = std::min(kBins - 1, static_cast<int>(a / (2 * M_PI) * kBins));
      bx[bin] += dx;
      by[bin] += dy;
    }
  double sx = 0, sy = 0;
  for (int b = 0; b < kWindow; ++b) {
    sx += bx[b];
    sy += by[b];
  }
  double best = -1, best_angle = 0;
  for (int start = 0; start < kBins; ++start) {
    const double n = sx * sx + sy * sy;
    if (n > best) {
      best = n;
      best_angle = std::atan2(sy, sx);
    }
    sx += bx[(start + kWindow) % kBins] - bx[start];
    sy += by[(start + kWindow) % kBins] - by[start];
  }
  return static_cast<float>(best_angle);
}

void describe(const Integral& I, const SurfKeypoint& k, bool extended, float* out) {
  const float s = k.scale;
  const double co = std::cos(k.angle), si = std::sin(k.angle);
  const int half = std::max(1, static_cast<int>(std::lround(s)));  // wavelet side 2s
  const Weights& W = weights();
  const int dims = extended ? 8 : 4;
  std::fill(out, out + 16 * dims, 0.0f);
  for (int a = 0; a < 20; ++a)
    for (int b = 0; b < 20; ++b) {
      const double u = (a - 9.5) * s, v = (b - 9.5) * s;  // keypoint frame: u along the orientation
      const int x = static_cast<int>(std::lround(k.x + co * u - si * v));
      const int y = static_cast<int>(std::lround(k.y + si * u + co * v));
      const double g = W.desc[a][b];
      double hx, hy;
      I.haarXY(y, x, half, hx, hy);
      const double dx = g * (co * hx + si * hy);   // along the orientation
      const double dy = g * (-si * hx + co * hy);  // across it
      float* cell = out + ((b / 5) * 4 + (a / 5)) * dims;
      if (!extended) {
        cell[0] += static_cast<float>(dx);
        cell[1] += static_cast<float>(dy);
        cell[2] += static_cast<float>(std::abs(dx));
        cell[3] += static_cast<float>(std::abs(dy));
      } else {
        const int ox = dy < 0 ? 0 : 2, oy = dx < 0 ? 4 : 6;
        cell[ox] += static_cast<float>(dx);
        cell[ox + 1] += static_cast<float>(std::abs(dx));
        cell[oy] += static_cast<float>(dy);
        cell[oy + 1] += static_cast<float>(std::abs(dy));
      }
    }
  double n = 0;
  for (int i = 0; i < 16 * dims; ++i) n += static_cast<double>(out[i]) * out[i];
  n = std::sqrt(n);
  if (n > 0)
    for (int i = 0; i < 16 * dims; ++i) out[i] = static_cast<float>(out[i] / n);
}

std::vector<SurfKeypoint> capLargest(std::vector<SurfKeypoint> kps, int max_n) {
  std::sort(kps.begin(), kps.end(),
            [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.scale != b.scale ? a.scale > b.scale : a.response > b.response; });
  kps.resize(static_cast<std::size_t>(max_n));
  return kps;
}

std::vector<SurfKeypoint> capSpread(std::vector<SurfKeypoint> kps, int max_n, int grid, int width, int height) {
  std::sort(kps.begin(), kps.end(), [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.response > b.response; });
  const int cells = grid * grid;
  const int quota = std::max(1, max_n / cells);
  std::vector<int> count(static_cast<std::size_t>(cells), 0);
  std::vector<SurfKeypoint> out, rest;
  for (const SurfKeypoint& k : kps) {
    const int cx = std::clamp(static_cast<int>(k.x * grid / width), 0, grid - 1);
    const int cy = std::clamp(static_cast<int>(k.y * grid / height), 0, grid - 1);
    int& n = count[static_cast<std::size_t>(cy * grid + cx)];
    if (n < quota) {
      ++n;
      out.push_back(k);
    } else {
      rest.push_back(k);
    }
  }
  for (const SurfKeypoint& k : rest) {  // strongest of the remainder fill up the cap
    if (static_cast<int>(out.size()) >= max_n) break;
    out.push_back(k);
  }
  if (static_cast<int>(out.size()) > max_n) {
    std::sort(out.begin(), out.end(), [](const SurfKeypoint& a, const SurfKeypoint& b) { return a.response > b.response; });
    out.resize(static_cast<std::size_t>(max_n));
  }
  return out;
}

}  // namespace

std::vector<cv::KeyPoint> SurfFeatures::toCv() const {
  std::vector<cv::KeyPoint> out;
  out.reserve(keypoints.size());
  for (const SurfKeypoint& k : keypoints)
    out.emplace_back(k.x, k.y, k.scale * 9.0f / 1.2f, static_cast<float>(k.angle * 180.0 / M_PI), k.response, 0, k.laplacian);
  return out;
}

cv::Mat integralImage(const cv::Mat& gray) {
  if (gray.type() != CV_8UC1) throw std::invalid_argument("integralImage: expects an 8-bit grey image");
  cv::Mat ii;
  cv::integral(gray, ii, CV_32S);
  return ii;
}

namespace {
// The keypoints of one image at its own size, before the cap.
std::vector<SurfKeypoint> findKeypoints(const cv::Mat& gray, const Integral& I, const SurfOptions& o) {
  std::vector<SurfKeypoint> found;
  for (int oc = 0; oc < o.octaves; ++oc) {
    const int step = o.init_step << oc;
    std::vector<Layer> layers(static_cast<std::size_t>(o.intervals));
    bool fits = true;
    for (int i = 0; i < o.intervals; ++i) {
      Layer& L = layers[static_cast<std::size_t>(i)];
      L.size = 3 * ((1 << (oc + 1)) * (i + 1) + 1);
      L.step = step;
      if (L.size >= std::min(gray.rows, gray.cols)) fits = false;
    }
    if (!fits) break;
    for (Layer& L : layers) computeLayer(I, L, o.threads);
    for (int i = 1; i + 1 < o.intervals; ++i) {
      const Layer &b = layers[static_cast<std::size_t>(i - 1)], &m = layers[static_cast<std::size_t>(i)],
                  &t = layers[static_cast<std::size_t>(i + 1)];
      const int margin = t.margin + 1;
      for (int r = margin; r < m.rows - margin; ++r)
        for (int c = margin; c < m.cols - margin; ++c) {
          const float v = m.at(r, c);
          if (v < o.hessian_threshold || !isMax(b, m, t, r, c)) continue;
          double off[3];
          int rr = r, cc = c;
          if (!interpolate(b, m, t, rr, cc, off)) continue;
          if (o.refine_location) {
            bool inside = true;
            for (int it = 0; it < 3 && (std::abs(off[0]) > 0.5 || std::abs(off[1]) > 0.5); ++it) {
              cc += static_cast<int>(std::lround(off[0]));
              rr += static_cast<int>(std::lround(off[1]));
              if (rr < margin || rr >= m.rows - margin || cc < margin || cc >= m.cols - margin || !interpolate(b, m, t, rr, cc, off)) {
                inside = false;
                break;
              }
            }
            if (!inside || std::abs(off[0]) > 0.5 || std::abs(off[1]) > 0.5 || std::abs(off[2]) > 1.0) continue;
          } else if (std::abs(off[0]) > 1.0 || std::abs(off[1]) > 1.0 || std::abs(off[2]) > 1.0) {
            continue;
          }
          SurfKeypoint k;
          k.x = static_cast<float>((cc + off[0]) * step);
          k.y = static_cast<float>((rr + off[1]) * step);
          const double size = m.size + off[2] * (t.size - m.size);
          k.scale = static_cast<float>(1.2 * size / 9.0);
          k.response = v;
          k.laplacian = m.lap[static_cast<std::size_t>(rr) * m.cols + cc];
          found.push_back(k);
        }
    }
  }
  return found;
}

// The doubled image: pixel x2 covers the image's (x2 + 0.5) / 2 - 0.5 (cv::resize's centres).
SurfFeatures detectUpsampled(const cv::Mat& gray, const SurfOptions& o_in) {
  cv::Mat big;
  cv::resize(gray, big, cv::Size(2 * gray.cols, 2 * gray.rows), 0, 0, cv::INTER_LINEAR);
  SurfOptions o = o_in;
  o.upsample = "off";
  o.octaves = std::min(8, o_in.octaves + 1);
  SurfFeatures f = detectSurf(big, o);
  for (SurfKeypoint& k : f.keypoints) {
    k.x = k.x / 2 - 0.25f;
    k.y = k.y / 2 - 0.25f;
    k.scale /= 2;
  }
  return f;
}
}  // namespace

SurfFeatures detectSurf(const cv::Mat& gray, const SurfOptions& o) {
  o.validate();
  if (gray.empty() || gray.type() != CV_8UC1) throw std::invalid_argument("detectSurf: expects a non-empty 8-bit grey image");
  if (o.upsample == "on") return detectUpsampled(gray, o);
  const cv::Mat ii = integralImage(gray);
  const Integral I(ii);
  std::vector<SurfKeypoint> found = findKeypoints(gray, I, o);
  if (o.upsample == "auto" && o.max_keypoints > 0 && static_cast<int>(found.size()) < o.max_keypoints) return detectUpsampled(gray, o);
  if (o.max_keypoints > 0 && static_cast<int>(found.size()) > o.max_keypoints)
    found = o.keep == "largest" ? capLargest(std::move(found), o.max_keypoints)
                                : capSpread(std::move(found), o.max_keypoints, o.grid, gray.cols, gray.rows);
  SurfFeatures f;
  f.keypoints = std::move(found);
  const int dims = o.extended ? 128 : 64;
  f.descriptors.create(static_cast<int>(f.keypoints.size()), dims, CV_32F);
  parallelFor(f.keypoints.size(), o.threads, [&](std::size_t b, std::size_t e) {
    for (std::size_t i = b; i < e; ++i) {
      SurfKeypoint& k = f.keypoints[i];
      k.angle = o.upright ? 0.0f : orientation(I, k);
      describe(I, k, o.extended, f.descriptors.ptr<float>(static_cast<int>(i)));
    }
  });
  return f;
}

}  // namespace bench
