#pragma once
// A point and its observations: triangulating a track's point from the cameras that see it, and
// which observations a point keeps when the cameras have moved (the mapper's outlier filter).
// Numerics only; the observations are given as cameras (cam_from_world) and pixels, in the same
// order, and answers are indices into them.
#include <optional>
#include <vector>

#include "src/sfm/two_view.h"

namespace bench {

struct TrackPoint {
  Vec3 X;
  std::vector<std::size_t> kept;  // the observations that are in front of their camera and reproject within the threshold
};

// The point of a track seen by `cams` at `px` (two or more): linear triangulation, kept when the
// rays meet at `min_angle_rad` or more and at least two observations are in front of their
// camera and reproject within `max_px`; none otherwise.
std::optional<TrackPoint> triangulateTrackPoint(const std::vector<CameraPose>& cams, const std::vector<Eigen::Vector2d>& px, const Intrinsics& K,
                                                double min_angle_rad, double max_px);

// The observations of point X that reproject within `max_px`; none when fewer than two do or
// when their rays meet at less than `min_angle_rad` (the point is then dropped).
std::vector<std::size_t> observationsToKeep(const Vec3& X, const std::vector<CameraPose>& cams, const std::vector<Eigen::Vector2d>& px,
                                            const Intrinsics& K, double max_px, double min_angle_rad);

}  // namespace bench
