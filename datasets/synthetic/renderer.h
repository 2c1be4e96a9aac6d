#pragma once
// Ray-casting renderer of a synthetic scene: colour (8-bit BGR) and z-depth (metres).
#include <opencv2/core.hpp>

#include "datasets/dataset.h"
#include "datasets/synthetic/quad_scene.h"

namespace bench {

struct RenderedView {
  cv::Mat color;  // CV_8UC3, BGR
  cv::Mat depth;  // CV_32F, metres along the optical axis, 0 where nothing is hit
};

RenderedView renderView(const QuadScene& scene, const Intrinsics& K, const Pose& world_from_cam);

}  // namespace bench
