#pragma once
// A random walk of camera poses (steps of ~10 cm, mostly level, turning a few degrees a pose),
// the same for a seed: the trajectories the numerics' tests evaluate.
#include <random>

#include "src/core/geometry.h"
#include "src/core/trajectory.h"

namespace bench {

inline Trajectory randomWalk(std::size_t n, unsigned seed, double dt = 0.1) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> N(0, 1);
  Trajectory t;
  Vec3 p = Vec3::Zero();
  Mat3 R = Mat3::Identity();
  for (std::size_t i = 0; i < n; ++i) {
    p += Vec3(N(rng), N(rng), 0.3 * N(rng)) * 0.1;
    R = R * Eigen::AngleAxisd(0.05 * N(rng), Vec3(N(rng), N(rng), N(rng)).normalized()).toRotationMatrix();
    t.push(static_cast<double>(i) * dt, makePose(R, p));
  }
  return t;
}

}  // namespace bench
