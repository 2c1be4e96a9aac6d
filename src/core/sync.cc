#include "src/core/sync.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace bench {
namespace {

// Nearest stamp in sorted `s` to value v; on ties the lower index (numpy argmin semantics).
std::size_t nearest(const std::vector<double>& s, double v) {
  auto it = std::lower_bound(s.begin(), s.end(), v);
  if (it == s.begin()) return 0;
  if (it == s.end()) return s.size() - 1;
  const std::size_t hi = static_cast<std::size_t>(it - s.begin());
  const std::size_t lo = hi - 1;
  const double dlo = std::abs(s[lo] - v), dhi = std::abs(s[hi] - v);
  return dlo <= dhi ? lo : hi;
}

Association associateEvo(const Trajectory& ref, const Trajectory& est, double max_diff) {
  const bool est_longer = est.size() > ref.size();
  const std::vector<double>& shorter = est_longer ? ref.stamps : est.stamps;
  const std::vector<double>& longer = est_longer ? est.stamps : ref.stamps;
  Association a;
  for (std::size_t i = 0; i < shorter.size(); ++i) {
    const std::size_t j = nearest(longer, shorter[i]);
    if (std::abs(longer[j] - shorter[i]) <= max_diff) {
      a.ref.push_back(est_longer ? i : j);
      a.est.push_back(est_longer ? j : i);
    }
  }
  return a;
}

Association associateTum(const Trajectory& ref, const Trajectory& est, double max_diff) {
  // Candidate pairs within max_diff (window search over the sorted estimate), then greedy.
  std::vector<std::tuple<double, double, double, std::size_t, std::size_t>> cand;
  for (std::size_t i = 0; i < ref.size(); ++i) {
    const double a = ref.stamps[i];
    auto lo = std::lower_bound(est.stamps.begin(), est.stamps.end(), a - max_diff);
    for (auto it = lo; it != est.stamps.end() && *it <= a + max_diff; ++it) {
      const double d = std::abs(a - *it);
      if (d < max_diff) cand.emplace_back(d, a, *it, i, static_cast<std::size_t>(it - est.stamps.begin()));
    }
  }
  std::sort(cand.begin(), cand.end());
  std::vector<char> used_ref(ref.size(), 0), used_est(est.size(), 0);
  std::vector<std::pair<std::size_t, std::size_t>> m;
  for (const auto& c : cand) {
    const std::size_t i = std::get<3>(c), j = std::get<4>(c);
    if (used_ref[i] || used_est[j]) continue;
    used_ref[i] = used_est[j] = 1;
    m.emplace_back(i, j);
  }
  std::sort(m.begin(), m.end());
  Association a;
  for (const auto& p : m) {
    a.ref.push_back(p.first);
    a.est.push_back(p.second);
  }
  return a;
}

}  // namespace

Association associate(const Trajectory& ref, const Trajectory& est, AssociationMode mode, double max_diff) {
  if (mode == AssociationMode::Index) {
    Association a;
    const std::size_t n = std::min(ref.size(), est.size());
    a.ref.resize(n);
    a.est.resize(n);
    std::iota(a.ref.begin(), a.ref.end(), 0);
    std::iota(a.est.begin(), a.est.end(), 0);
    return a;
  }
  if (!ref.hasStamps() || !est.hasStamps()) throw std::invalid_argument("association by timestamp needs timestamps in both trajectories");
  return mode == AssociationMode::Evo ? associateEvo(ref, est, max_diff) : associateTum(ref, est, max_diff);
}

}  // namespace bench
