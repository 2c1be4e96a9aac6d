#pragma once
// VisualSFM's NVM_V3 model files: read (errors name file:line) and write. A file holds one or
// more models; each model: cameras ("name focal qw qx qy qz cx cy cz radial 0": the rotation is
// world-to-camera, the centre in world coordinates) and points ("x y z r g b n" then n
// measurements "image feature x y"). A model of 0 cameras ends the list.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "src/core/geometry.h"
#include "src/core/trajectory.h"

namespace bench {

struct NvmCamera {
  std::string name;
  double focal = 0;
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();  // world-to-camera
  Vec3 center = Vec3::Zero();                                    // in the world
  double radial = 0;
  long line = 0;
  Pose worldFromCam() const;
};

struct NvmMeasurement {
  long image = 0, feature = 0;
  double x = 0, y = 0;
};

struct NvmPoint {
  Vec3 xyz = Vec3::Zero();
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};
  std::vector<NvmMeasurement> measurements;
};

struct NvmModel {
  std::vector<NvmCamera> cameras;
  std::vector<NvmPoint> points;
};

struct NvmFile {
  std::optional<std::array<double, 4>> fixed_k;  // "NVM_V3 FixedK fx cx fy cy"
  std::vector<NvmModel> models;
  const NvmModel& largest() const;  // the model with the most cameras (throws when none)
};

NvmFile readNvm(const std::string& path);
void writeNvm(const std::string& path, const NvmFile& f);  // atomic, 17 significant digits

// The largest model's cameras as a trajectory: stamps from the numbers the image names start with
// (as readColmapImages), else the cameras in name order without stamps.
Trajectory readNvmTrajectory(const std::string& path);

}  // namespace bench
