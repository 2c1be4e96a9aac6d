#pragma once
// COLMAP's text model (cameras.txt, images.txt, points3D.txt): read and write.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "src/core/geometry.h"

namespace bench {

struct ColmapImage {
  long id = 0;
  long camera_id = 1;
  std::string name;
  Pose cam_from_world = Pose::Identity();
  std::vector<std::array<double, 2>> points2d;
  std::vector<long> point3d_ids;  // -1 where the keypoint has no 3D point
  long line = 0;                  // where it was read from
};

struct ColmapPoint {
  long id = 0;
  Vec3 xyz = Vec3::Zero();
  std::array<std::uint8_t, 3> rgb{{0, 0, 0}};
  double error = 0;
  std::vector<std::pair<long, long>> track;  // (image id, keypoint index)
};

struct ColmapCamera {
  long id = 1;
  std::string model = "PINHOLE";
  int width = 0, height = 0;
  std::vector<double> params;
};

struct ColmapModel {
  std::vector<ColmapCamera> cameras;
  std::vector<ColmapImage> images;
  std::vector<ColmapPoint> points;
};

// Reads one images.txt (errors name the file and line).
std::vector<ColmapImage> readColmapImagesFile(const std::string& path);
// Reads dir/images.txt and dir/points3D.txt (and cameras.txt when present).
ColmapModel readColmapModel(const std::string& dir);
// Writes cameras.txt, images.txt, points3D.txt into dir (atomically, each).
void writeColmapModel(const std::string& dir, const ColmapModel& m);

}  // namespace bench
