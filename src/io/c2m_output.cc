#include "src/io/c2m_output.h"

#include <cmath>
#include <cstdio>

namespace bench {

nlohmann::json c2mToJson(const C2MStats& s, bool signed_distance) {
  // A statistic over no distances is absent (n/a), never 0.
  nlohmann::json within = nlohmann::json::array();
  for (const auto& w : s.within) {
    nlohmann::json j = {{"max_distance_m", w.threshold}, {"share", w.share}, {"count", w.count}};
    if (w.count > 0) {
      j["mean_m"] = w.mean;
      j["std_m"] = w.std;
    }
    within.push_back(j);
  }
  nlohmann::json j = {{"signed", signed_distance}, {"points", s.points}, {"measured", s.measured}, {"invalid", s.invalid}, {"within", within}};
  if (s.measured == 0) return j;
  j.update({{"mean_abs_m", s.mean_abs},
            {"mean_signed_m", s.mean_signed},
            {"std_abs_m", s.std_abs},
            {"rmse_m", s.rmse},
            {"median_abs_m", s.median_abs},
            {"p90_m", s.p90},
            {"p95_m", s.p95},
            {"p99_m", s.p99},
            {"max_abs_m", s.max_abs},
            {"histogram", {{"edges_m", s.histogram_edges}, {"counts", s.histogram}}}});
  return j;
}

std::string c2mToText(const C2MStats& s) {
  std::string o;
  char b[256];
  std::snprintf(b, sizeof b, "points %zu, measured %zu, invalid (NaN or beyond the cap) %zu\n", s.points, s.measured, s.invalid);
  o += b;
  o += "  max distance (m)   share within   mean (m)    std (m)\n";
  for (const auto& w : s.within) {
    if (w.count > 0)
      std::snprintf(b, sizeof b, "  %16.3f   %11.1f%%   %8.4f   %8.4f\n", w.threshold, 100 * w.share, w.mean, w.std);
    else
      std::snprintf(b, sizeof b, "  %16.3f   %11.1f%%   %8s   %8s\n", w.threshold, 100 * w.share, "n/a", "n/a");
    o += b;
  }
  if (s.measured == 0) return o + "|d|: n/a (no point could be measured)\n";
  std::snprintf(b, sizeof b, "|d|: mean %.4f, median %.4f, rmse %.4f, p95 %.4f, max %.4f m; signed mean %.4f m\n", s.mean_abs, s.median_abs, s.rmse,
                s.p95, s.max_abs, s.mean_signed);
  o += b;
  return o;
}

void writeC2MClouds(const std::string& path, const std::string& colored_path, const std::vector<Eigen::Vector3f>& points, const std::vector<float>& d,
                    double color_max) {
  PointCloudView c;  // the caller's arrays, not copies: clouds can be large
  c.points = &points;
  c.scalars.emplace_back("C2M_distance", &d);
  writePly(path, c);
  if (colored_path.empty()) return;
  c.scalars.clear();
  std::vector<std::array<std::uint8_t, 3>> colors;
  colors.reserve(points.size());
  for (float v : d) {
    if (!std::isfinite(v)) {
      colors.push_back({128, 128, 128});
      continue;
    }
    const double t = std::min(1.0, std::abs(v) / color_max);
    // blue -> green -> red
    const double r = std::clamp(2 * t - 1, 0.0, 1.0), g = 1 - std::abs(2 * t - 1), bl = std::clamp(1 - 2 * t, 0.0, 1.0);
    colors.push_back({static_cast<std::uint8_t>(255 * r), static_cast<std::uint8_t>(255 * g), static_cast<std::uint8_t>(255 * bl)});
  }
  c.colors = &colors;
  writePly(colored_path, c);
}

}  // namespace bench
