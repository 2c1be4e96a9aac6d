#include "src/core/metrics.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bench {

PoseErrors absolutePoseErrors(const Trajectory& gt, const Trajectory& est) {
  if (gt.size() != est.size()) throw std::invalid_argument("absolutePoseErrors: sizes differ");
  PoseErrors e;
  const std::size_t n = gt.size();
  e.translation.resize(n);
  e.rotation.resize(n);
  e.yaw.resize(n);
  e.pitch.resize(n);
  e.roll.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Pose E = relativePose(gt.poses[i], est.poses[i]);
    e.translation[i] = (gt.position(i) - est.position(i)).norm();
    const Mat3 R = E.block<3, 3>(0, 0);
    e.rotation[i] = rotationAngle(R);
    const Vec3 ypr = yawPitchRoll(R);
    e.yaw[i] = std::abs(ypr[0]);
    e.pitch[i] = std::abs(ypr[1]);
    e.roll[i] = std::abs(ypr[2]);
  }
  return e;
}

std::vector<std::pair<std::size_t, std::size_t>> rpePairs(const Trajectory& t, const RpeOptions& o) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  const std::size_t n = t.size();
  if (n < 2) return pairs;
  if (o.unit == DeltaUnit::Frames) {
    const std::size_t d = static_cast<std::size_t>(o.delta);
    if (d < 1) throw std::invalid_argument("RPE delta in frames must be at least 1");
    if (o.all_pairs) {
      for (std::size_t i = 0; i + d < n; ++i) pairs.emplace_back(i, i + d);
    } else {
      for (std::size_t i = 0; i + d < n; i += d) pairs.emplace_back(i, i + d);
    }
    return pairs;
  }
  if (!(o.delta > 0)) throw std::invalid_argument("RPE delta in metres must be positive");
  if (o.all_pairs) {
    const std::vector<double> dist = pathLengths(t);
    const double tol = o.rel_tol * o.delta;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      // dist is non-decreasing, so |(dist[j] - dist[i]) - delta| falls then rises with j: the
      // reference's argmin (first index on ties) is next to where dist[i] + delta would go.
      const auto from = dist.begin() + static_cast<long>(i) + 1;
      const std::size_t k = static_cast<std::size_t>(std::lower_bound(from, dist.end(), dist[i] + o.delta) - dist.begin());
      std::size_t best = n;
      double best_err = 0;
      for (std::size_t c = (k >= i + 3 ? k - 2 : i + 1); c <= k + 1 && c < n; ++c) {
        const std::size_t j = static_cast<std::size_t>(std::lower_bound(from, dist.end(), dist[c]) - dist.begin());
        const double err = std::abs((dist[j] - dist[i]) - o.delta);
        if (best == n || err < best_err || (err == best_err && j < best)) {
          best = j;
          best_err = err;
        }
      }
      if (best < n && best_err <= tol) pairs.emplace_back(i, best);
    }
  } else {
    std::vector<std::size_t> ids;
    double path = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (i > 0) path += (t.position(i) - t.position(i - 1)).norm();
      if (path >= o.delta) {
        ids.push_back(i);
        path = 0.0;
      }
    }
    for (std::size_t k = 0; k + 1 < ids.size(); ++k) pairs.emplace_back(ids[k], ids[k + 1]);
  }
  return pairs;
}

RelativeErrors relativePoseErrors(const Trajectory& gt, const Trajectory& est, const RpeOptions& o) {
  if (gt.size() != est.size()) throw std::invalid_argument("relativePoseErrors: sizes differ");
  RelativeErrors r;
  r.pairs = rpePairs(est, o);
  r.translation.reserve(r.pairs.size());
  r.rotation.reserve(r.pairs.size());
  for (const auto& [i, j] : r.pairs) {
    const Pose q = relativePose(gt.poses[i], gt.poses[j]);
    const Pose p = relativePose(est.poses[i], est.poses[j]);
    const Pose E = relativePose(q, p);
    r.translation.push_back(E.block<3, 1>(0, 3).norm());
    r.rotation.push_back(rotationAngle(E.block<3, 3>(0, 0)));
  }
  return r;
}

SegmentErrors kittiSegmentErrors(const Trajectory& gt, const Trajectory& est, const std::vector<double>& lengths, std::size_t step) {
  if (gt.size() != est.size()) throw std::invalid_argument("kittiSegmentErrors: sizes differ");
  // The devkit's definitions, evaluated in double precision (as the reference figures are).
  const std::vector<double> dist = pathLengths(gt);
  SegmentErrors out;
  double t_sum = 0, r_sum = 0;
  for (std::size_t first = 0; first < gt.size(); first += step) {
    for (double len_d : lengths) {
      const double len = len_d;
      long last = -1;
      for (std::size_t i = first; i < dist.size(); ++i)
        if (dist[i] > dist[first] + len) {
          last = static_cast<long>(i);
          break;
        }
      if (last < 0) continue;
      const Pose dg = gt.poses[first].inverse() * gt.poses[static_cast<std::size_t>(last)];
      const Pose de = est.poses[first].inverse() * est.poses[static_cast<std::size_t>(last)];
      const Pose err = de.inverse() * dg;
      const double d = 0.5 * (err(0, 0) + err(1, 1) + err(2, 2) - 1.0);
      const double r_err = std::acos(std::max(std::min(d, 1.0), -1.0));
      const double t_err = err.block<3, 1>(0, 3).norm();
      t_sum += t_err / len;
      r_sum += r_err / len;
      ++out.segments;
    }
  }
  if (out.segments > 0) {
    out.translation = t_sum / static_cast<double>(out.segments);
    out.rotation = r_sum / static_cast<double>(out.segments);
  }
  return out;
}

std::vector<double> defaultSubtrajectoryLengths(const Trajectory& gt) {
  const double total = gt.size() ? pathLengths(gt).back() : 0.0;
  std::vector<double> out;
  for (double pct : {0.1, 0.2, 0.3, 0.4, 0.5}) {
    const double l = std::trunc(pct * total * 100.0) / 100.0;
    if (l > 0) out.push_back(l);
  }
  return out;
}

SubtrajectoryErrors subtrajectoryErrors(const Trajectory& gt, const Trajectory& est, double length) {
  SubtrajectoryErrors r;
  r.length = length;
  if (!(length > 0) || gt.size() != est.size()) return r;
  const std::vector<double> d = pathLengths(gt);
  const double tol = 0.2 * length;
  std::size_t j = 0;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    // The path length is non-decreasing: the best end moves forward with the start.
    const double want = d[i] + length;
    j = std::max(j, i);
    while (j + 1 < d.size() && std::abs(d[j + 1] - want) < std::abs(d[j] - want)) ++j;  // the first of ties, as rpg
    if (!(std::abs(d[j] - want) < tol)) continue;
    const Pose E = relativePose(relativePose(gt.poses[i], gt.poses[j]), relativePose(est.poses[i], est.poses[j]));
    const double t = E.block<3, 1>(0, 3).norm();
    r.translation.push_back(t);
    r.translation_percent.push_back(100.0 * t / length);
    r.rotation_deg.push_back(rotationAngle(E.block<3, 3>(0, 0)) * 180.0 / M_PI);
    const Mat3 Rj = est.poses[j].block<3, 3>(0, 0);
    const Mat3 Ew = Rj * E.block<3, 3>(0, 0) * Rj.transpose();
    r.yaw_deg.push_back(std::abs(yawPitchRoll(Ew)[0]) * 180.0 / M_PI);
    ++r.pairs;
  }
  return r;
}

}  // namespace bench
