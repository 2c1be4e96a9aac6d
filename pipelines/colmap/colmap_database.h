#pragma once
// Reading what COLMAP's feature_extractor and matchers wrote to their SQLite database: each
// image's keypoints and the verified (two-view geometry) inlier matches of each pair. Lets the
// SfM baseline's mapper run on COLMAP's front end (sfm `detector: colmap`), which tells the front
// end's share of an accuracy gap from the mapper's.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "src/core/camera.h"
#include "src/sfm/tracks.h"

namespace bench {

struct ColmapDatabaseImage {
  long id = 0;
  std::string name;
  // In the harness's pixel convention (the centre of the first pixel at (0, 0); COLMAP's is at
  // (0.5, 0.5)).
  std::vector<Eigen::Vector2d> keypoints;
  std::vector<float> scales;              // the keypoint's scale in pixels (from its affine shape)
  std::vector<float> orientations;        // its orientation in radians (from its affine shape; 0 without one)
  std::vector<std::uint8_t> descriptors;  // 128 a keypoint, as COLMAP stores them; read when asked for
};

struct ColmapDatabasePair {
  long image_a = 0, image_b = 0;             // COLMAP image ids, image_a < image_b
  int config = 0;                            // COLMAP's TwoViewGeometry::ConfigurationType
  std::vector<std::pair<int, int>> inliers;  // keypoint index in a, in b
};

struct ColmapDatabase {
  std::vector<ColmapDatabaseImage> images;  // by id
  std::vector<ColmapDatabasePair> pairs;    // verified pairs with a geometry and inliers
  std::size_t matched_pairs = 0;            // pairs the matcher matched (verified or not)
};

// Writes images (named as given), their keypoints and verified matches into `path`, a database
// COLMAP created (`colmap database_creator`: its own schema), for COLMAP's mapper: one PINHOLE
// camera (fx fy cx cy in the harness's convention; COLMAP's +0.5 is added), every pair's inliers
// as its matches and as a calibrated two-view geometry. Image ids are positions + 1. Throws
// bench::Error naming the file when it cannot be written.
struct ColmapDatabaseInput {
  Intrinsics K;                                         // with its width and height
  std::vector<std::string> names;                       // per image
  std::vector<std::vector<Eigen::Vector2d>> keypoints;  // per image, the harness's convention
  std::vector<std::vector<float>> scales;               // per image and keypoint
  std::vector<VerifiedPair> pairs;                      // image positions, a < b
};
void writeColmapDatabase(const std::string& path, const ColmapDatabaseInput& in);

// Throws bench::Error naming the file (and the table and row) when it cannot be read or holds a
// blob whose size does not match its rows and columns, or a match index out of range.
ColmapDatabase readColmapDatabase(const std::string& path, bool descriptors = false);

}  // namespace bench
