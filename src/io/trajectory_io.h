#pragma once
// Trajectory files: TUM, KITTI, EuRoC CSV, COLMAP images.txt, VisualSFM NVM (src/io/nvm.h). Readers name the file and line of
// any malformed entry, and check the result (finite poses, sorted unique stamps).
#include <string>

#include "src/core/trajectory.h"

namespace bench {

enum class TrajectoryFormat { Auto, Tum, Kitti, Euroc, Colmap, Nvm };

TrajectoryFormat parseTrajectoryFormat(const std::string& s);  // auto|tum|kitti|euroc|colmap|nvm
// Guess from the name and the first data line.
TrajectoryFormat detectTrajectoryFormat(const std::string& path);

// `times_path`: optional KITTI times file (one stamp per line) giving stamps to a KITTI file.
Trajectory readTrajectory(const std::string& path, TrajectoryFormat fmt = TrajectoryFormat::Auto, const std::string& times_path = "");

Trajectory readTum(const std::string& path);
Trajectory readKitti(const std::string& path, const std::string& times_path = "");
Trajectory readEuroc(const std::string& path);
// COLMAP images.txt: world-to-camera poses are inverted to camera-to-world. The stamp of an image
// is the number its file name starts with (TUM-style names); when a name has none, the images are
// ordered by name and carry no stamps.
Trajectory readColmapImages(const std::string& path);

// TUM format: "stamp tx ty tz qx qy qz qw", 9 decimals.
std::string formatTum(const Trajectory& t);
void writeTum(const std::string& path, const Trajectory& t);  // atomic

}  // namespace bench
