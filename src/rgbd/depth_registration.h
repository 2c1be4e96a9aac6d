#pragma once
// Depth not registered to colour (a Kinect's depth comes from its infrared camera, a few
// centimetres beside the colour camera: 7-Scenes, the synthetic scenes' depth_offset_*) made a
// depth map of the colour camera: every reading back-projected from where the depth camera sits,
// moved into the colour camera's frame and projected there, the nearest surface kept where
// several land on one pixel. The depth camera is taken to have the colour camera's orientation
// and intrinsics (its offset is what moves the readings most at a Kinect's baseline); its raw
// readings may carry a linear error, z = scale * raw + shift. Numerics only.
#include <opencv2/core.hpp>

#include "src/core/camera.h"
#include "src/core/geometry.h"
#include "src/util/option_table.h"
#include "src/rgbd/rgbd_options.h"

namespace bench {

// `depth`: CV_32F metres in the depth camera's pixels (0: no reading). The result: CV_32F metres
// along the colour camera's axis, in its pixels (0 where no reading lands). Identity: a copy.
cv::Mat registerDepth(const cv::Mat& depth, const Intrinsics& K, const DepthRegistration& r);

}  // namespace bench
