#pragma once
// What a config may set of the model tracker (src/tracker/model_tracker.h), of the loss test and
// the mode of the model-aided tracker (model_aided.h): light (no ViSP, no OpenCV), so that
// config checks and planning run without the numerics they configure.
#include <string>

namespace bench {

template <class T>
class OptionTable;

enum class TrackMode { ModelOnly, VoOnly, ModelVo };
TrackMode parseTrackMode(const std::string& s);  // "model-only", "vo-only", "model+vo"
std::string toString(TrackMode m);

struct ModelTrackerOptions {
  bool edges = true, klt = false, depth = false;  // feature types
  std::string xml;                                // a ViSP XML settings file, loaded first (the options below then override it)
  // Moving edges.
  int me_mask_size = 5, me_mask_number = 180, me_range = 8, me_sample_step = 4;
  double me_threshold = 10000, me_mu1 = 0.5, me_mu2 = 0.5;
  // KLT points.
  int klt_max_features = 300, klt_window = 5, klt_block = 3, klt_pyramid = 3, klt_mask_border = 5;
  double klt_quality = 0.01, klt_min_distance = 5, klt_harris = 0.01;
  // Dense depth.
  int depth_step = 4;
  // Visibility: faces are clipped by the near/far planes and the field of view, so model parts
  // behind the camera are never projected; a face appears/disappears at these angles to the view.
  double near = 0.05, far = 100;
  bool fov_clipping = true, scanline = false;
  double angle_appear_deg = 70, angle_disappear_deg = 80;
  static const OptionTable<ModelTrackerOptions>& table();  // src/tracker/tracker_options.cc
  void validate() const;                                   // the table's check, then: a feature type, near < far, appear <= disappear
};

// When a model-tracker result is not trusted.
struct LossThresholds {
  double max_projection_error_deg = 30;  // ViSP's projection error
  int min_features = 20;                 // valid features
  double max_residual = 0.5;             // rms residual of the pose estimate (0: not checked)
  // A pose that jumps this far from the prediction (odometry) is not trusted (0: not checked).
  double max_jump_m = 0.05;
  static const OptionTable<LossThresholds>& table();  // src/tracker/tracker_options.cc
  void validate() const;                              // the table's check
};

// ViSP's version (the one the harness was built with), for versions.json.
std::string vispVersion();

}  // namespace bench
