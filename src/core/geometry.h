#pragma once
// Rigid and similarity transforms on 4x4 homogeneous matrices, as the evaluator uses them.
// Poses are kept as plain 4x4 matrices (not forced orthonormal), so that trajectories read
// from files are used exactly as written, like the reference evaluator does.
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace bench {

using Pose = Eigen::Matrix4d;
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Pose from translation and unit-or-not quaternion (x, y, z, w); the quaternion is normalised.
Pose poseFromQuaternion(const Vec3& t, double qx, double qy, double qz, double qw);
// Why (qx, qy, qz, qw) is no rotation ("" when it is one): not finite, or a norm far from 1
// (outside [0.5, 2]; an all-zero quaternion would otherwise silently become the identity).
std::string quaternionProblem(double qx, double qy, double qz, double qw);
// Why the 3x3 block is no rotation ("" when it is one, up to the rounding of files written with
// few digits: |R^T R - I| <= 1e-2 and det(R) > 0).
std::string rotationProblem(const Mat3& R);
// Pose from rotation and translation.
Pose makePose(const Mat3& R, const Vec3& t);
// Inverse of a rigid transform, using the transpose of the rotation block.
Pose inverseRigid(const Pose& p);
// a^-1 * b.
Pose relativePose(const Pose& a, const Pose& b);
// Unit quaternion (x, y, z, w) of a rotation matrix, w >= 0.
Eigen::Vector4d quaternionFromRotation(const Mat3& R);
// Rotation angle (radians) of the rotation matrix, through its quaternion (robust near 0 and pi).
double rotationAngle(const Mat3& R);
// Z-Y-X Euler angles (yaw about z, pitch about y, roll about x), radians: R = Rz(yaw) Ry(pitch) Rx(roll).
Vec3 yawPitchRoll(const Mat3& R);

// A similarity transform: y = s * R * x + t.
struct Sim3 {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  double s = 1.0;
  Vec3 apply(const Vec3& x) const { return s * (R * x) + t; }
  // Applies to a pose: position scaled then moved, orientation rotated.
  Pose apply(const Pose& p) const;
};

// Least-squares similarity (or rigid, with_scale=false) transform mapping the columns of x onto
// the columns of y (Umeyama 1991). Requires at least 2 columns (3 for a unique rotation). Throws
// std::invalid_argument when the alignment is undefined: the target points (ground truth) all
// in one place, or, with scale, the source points (estimate) all in one place.
Sim3 umeyamaAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale);
// The 4-DoF alignment of visual-inertial estimates (rpg_trajectory_evaluation's posyaw): the turn
// about the ground truth's z axis (gravity) and the translation minimising sum |y - (s Rz x + t)|^2,
// in closed form (Rz maximises trace(Rz C), C = sum (x_i - x̄)(y_i - ȳ)^T); s = 1, or with_scale
// its least-squares value for that turn. Throws like umeyamaAlignment.
Sim3 yawAlignment(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, bool with_scale);
// The least-squares scale (with_scale) and translation of y ~ s R x + t for a given rotation R.
// Throws like umeyamaAlignment when they are undefined.
Sim3 alignmentWithRotation(const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& y, const Mat3& R, bool with_scale);

// Points on a line fix no rotation about that line: a least-squares alignment onto them is free to
// turn about it (Umeyama's answer is then set by the estimate's noise). Returns the line's unit
// direction when the second principal spread of `y` is below `ratio` times the first, else none.
constexpr double kCollinearRatio = 1e-3;
std::optional<Vec3> collinearAxis(const Eigen::Matrix3Xd& y, double ratio = kCollinearRatio);
// The angle (radians) of the rotation Rot about `axis` that best maps the orientations `est`
// onto `gt` (least squares on the rotation matrices: max sum trace(gt_i^T Rot est_i)).
double rotationAboutAxis(const std::vector<Mat3>& est, const std::vector<Mat3>& gt, const Vec3& axis);
// The rotation by `angle` about `axis` (unit).
Mat3 axisRotation(const Vec3& axis, double angle);

}  // namespace bench
