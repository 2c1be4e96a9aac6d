#pragma once
// How well the poses an alignment was fitted to determine it (docs/metrics.md, "Partial runs").
// A Sim(3) fitted to 3 poses matches them almost exactly whatever the estimate was: its ATE is
// not a measurement, and the absolute rotation errors then measure the alignment's own freedom.
// Such a run is `partial`: its numbers are kept, marked, and never the best of a table. Numerics
// only.
#include <optional>
#include <string>

#include "src/core/geometry.h"

namespace bench {

// The least number of poses per degree of freedom of the alignment: with n poses and p degrees
// of freedom, the residuals keep 3n - p of their 3n degrees of freedom, and the expected squared
// ATE shrinks by that factor (least squares). n >= p keeps at least two thirds of them (the ATE
// at least 82 % of what the estimate's error would give without the fit).
constexpr double kMinAlignPosesPerDof = 1.0;
// Poses clustered for their error: a scaled alignment's least-squares scale shrinks towards 0 by
// sigma^2 / (sigma^2 + spread^2) (regression dilution: the estimate's error sigma per coordinate,
// the ground truth's spread per coordinate); above this share the fit absorbs the error it
// should measure, and the ATE is the spread's, not the estimate's.
constexpr double kMaxScaleDilution = 0.01;
// The fitted rotation's standard deviation (worst axis, from the residuals and the spread of the
// ground-truth positions) above which the positions do not determine it (nearly collinear): the
// positions' errors are not affected (a least-squares fit takes its degrees of freedom whatever
// the geometry), but every absolute rotation figure then measures the alignment: a warning.
constexpr double kMaxAlignRotationSdDeg = 1.0;

struct AlignmentSupport {
  std::size_t poses = 0;  // the poses the alignment was fitted to
  int dof = 0;            // its degrees of freedom
  // The fitted rotation's standard deviation about its worst-determined axis, in degrees (none
  // when the rotation is not fitted on the positions, or too few poses to estimate it).
  std::optional<double> rotation_sd_deg;
  std::optional<double> scale_dilution;  // scaled alignments: sigma^2 / (sigma^2 + spread^2)
  std::string partial_reason;            // "" when the poses determine the alignment
  std::string rotation_warning;          // "" when they determine its rotation
};

// `aligned`: the estimate's positions after the alignment, `gt`: the ground truth's, the poses it
// was fitted to (column i <-> i). `dof`: the alignment's degrees of freedom (`scaled`: it fits a
// scale); `name`: its name for the reason. `rotation`: how its rotation was fitted — on the positions (all three axes), on the
// positions about z only (posyaw), or not on the positions (orientations; none). `fixed_axis`: a
// direction whose turn was fitted on the orientations instead (collinear ground truth).
enum class RotationFrom { Positions, PositionsAboutZ, NotPositions };
AlignmentSupport alignmentSupport(const Eigen::Matrix3Xd& aligned, const Eigen::Matrix3Xd& gt, int dof, bool scaled, const std::string& name,
                                  RotationFrom rotation, const std::optional<Vec3>& fixed_axis = std::nullopt);

}  // namespace bench
