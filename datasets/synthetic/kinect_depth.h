#pragma once
// Depth as a structured-light camera (Kinect v1) measures it, from a rendered exact depth map.
// What the model does, each after a published property of the sensor (Khoshelham and Elberink
// 2012, "Accuracy and resolution of Kinect depth data"; Nguyen et al. 2012, "Modeling Kinect
// sensor noise"):
//   - depth comes from disparity d = b f / z against the projector (baseline b); d is measured
//     with noise (sigma_px) and in steps of 1/8 pixel, so both the noise and the quantisation
//     step of z grow with z^2 (2.9 mm steps at 1 m, 26 mm at 3 m for b = 7.5 cm, f = 580 px);
//   - no reading where the projector's pattern does not reach the surface the IR camera sees
//     (the shadow beside every foreground edge, on the side away from the projector), nor where
//     it returns too little light: surfaces seen at grazing angles (from 70 deg on, none beyond
//     82 deg) and dark ones (IR reflectance, taken as the rendered intensity, below 0.12);
//   - at depth edges the reading flickers from frame to frame: within `edge_px` of a jump, a
//     pixel is missing, takes a neighbour's depth (possibly across the edge) or keeps its own;
//   - nothing nearer than 0.5 m or beyond `max_range_m`.
// Numerics on images only; deterministic for a seed.
#include <cstdint>
#include <opencv2/core.hpp>

#include "datasets/dataset.h"

namespace bench {

struct KinectModel {
  double baseline_m = 0.075;          // IR camera to projector, along the IR camera's +x
  double disparity_sigma_px = 0.065;  // gives 1.5 mm at 1 m and 3.7 cm at 5 m with f = 580 px
  double disparity_step_px = 0.125;   // 1/8 pixel
  double min_range_m = 0.5, max_range_m = 6.0;
  double grazing_start_deg = 70, grazing_end_deg = 82;  // readings lost from the first, all lost at the second
  double dark_start = 0.12, dark_end = 0.04;            // intensity (0-1) where readings start to be lost / are all lost
  int edge_px = 2;
  double edge_jump = 0.05;  // a relative depth jump to a neighbour that makes an edge
};

// `depth`: exact z-depth of the IR camera's view (CV_32F metres, 0 = nothing); `projector_depth`:
// exact z-depth seen from the projector (the IR camera moved by +baseline along its x, same
// orientation and intrinsics `K`); `intensity`: the IR camera's view's reflectance (CV_8UC3
// or CV_8U). Returns the measured depth (CV_32F metres, 0 = no reading).
cv::Mat kinectDepth(const cv::Mat& depth, const cv::Mat& projector_depth, const cv::Mat& intensity, const Intrinsics& K, const KinectModel& m,
                    std::uint64_t seed);

}  // namespace bench
