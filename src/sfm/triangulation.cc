#include "src/sfm/triangulation.h"

namespace bench {

std::optional<TrackPoint> triangulateTrackPoint(const std::vector<CameraPose>& cams, const std::vector<Eigen::Vector2d>& px, const Intrinsics& K,
                                                double min_angle_rad, double max_px) {
  if (cams.size() < 2 || px.size() != cams.size()) return std::nullopt;
  std::vector<Vec3> centres;
  for (const CameraPose& c : cams) centres.push_back(c.centre());
  TrackPoint p;
  if (!triangulateDlt(cams, px, K, p.X)) return std::nullopt;
  if (triangulationAngle(centres, p.X) < min_angle_rad) return std::nullopt;
  for (std::size_t i = 0; i < cams.size(); ++i)
    if (cams[i].toCamera(p.X).z() > 0 && reprojectionError(cams[i], K, p.X, px[i]) < max_px) p.kept.push_back(i);
  if (p.kept.size() < 2) return std::nullopt;
  return p;
}

std::vector<std::size_t> observationsToKeep(const Vec3& X, const std::vector<CameraPose>& cams, const std::vector<Eigen::Vector2d>& px,
                                            const Intrinsics& K, double max_px, double min_angle_rad) {
  std::vector<std::size_t> keep;
  std::vector<Vec3> centres;
  for (std::size_t i = 0; i < cams.size(); ++i)
    if (reprojectionError(cams[i], K, X, px[i]) < max_px) {
      keep.push_back(i);
      centres.push_back(cams[i].centre());
    }
  if (keep.size() < 2 || triangulationAngle(centres, X) < min_angle_rad) keep.clear();
  return keep;
}

}  // namespace bench
