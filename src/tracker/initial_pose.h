#pragma once
// Offline initialisation of the model tracker (no clicking): the pose of the first frame from
// ViSP's pose file (MODEL.0.pos: cMo as tx ty tz thetaux thetauy thetauz), or by PnP from the 3D
// model points of ViSP's MODEL.init file and their pixel positions in the first image (a text
// file of "u v" lines in the same order: what a user would have clicked).
#include <string>
#include <vector>

#include "src/core/geometry.h"
#include "src/sfm/two_view.h"

namespace bench {

// ViSP's .init: the number of points, then X Y Z per point; '#' starts a comment.
std::vector<Vec3> readVispInitPoints(const std::string& path);
// Pixel positions "u v", one per line; '#' starts a comment.
std::vector<Eigen::Vector2d> readPixelPoints(const std::string& path);
// ViSP's .0.pos (a vpPoseVector of cMo): returns camera-to-object.
Pose readVispPosePose(const std::string& path);

struct PnpInit {
  Pose world_from_cam = Pose::Identity();
  double rms_px = 0;  // reprojection error of the points at the solved pose
};
// Solves the first pose from >= 4 correspondences (points in the world frame). Throws with the
// file names when there are too few points, the counts differ, or the points do not fit the
// image (reprojection error above max_rms_px: the points do not match the model).
PnpInit solveInitialPose(const std::vector<Vec3>& world, const std::vector<Eigen::Vector2d>& pixels, const Intrinsics& K, const std::string& what,
                         double max_rms_px = 10);

}  // namespace bench
