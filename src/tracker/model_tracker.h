#pragma once
// Model-based tracking of a 3D polygon model (ViSP CAO or WRL) in grey images: ViSP's
// vpMbGenericTracker with moving edges, optionally KLT points and dense depth, pose by virtual
// visual servoing with IRLS. This header keeps ViSP out of its users (one translation unit,
// visp_model_tracker.cc, includes ViSP).
#include <memory>
#include <opencv2/core.hpp>
#include <string>

#include "src/core/geometry.h"
#include "src/sfm/two_view.h"
#include "src/util/option_table.h"
#include "src/tracker/tracker_options.h"

namespace bench {

struct ModelTrackResult {
  bool ok = false;  // the tracker ran without an exception
  Pose world_from_cam = Pose::Identity();
  double projection_error_deg = 90;  // ViSP's mean angle between projected model edges and image gradients
  int features = 0;                  // valid features used by the last pose estimate
  double residual = 0;               // rms of the last virtual visual servoing residual
  std::string failure;               // the exception's message when !ok
};

// What the model-aided tracker needs from a model tracker (tests use stand-ins).
class FrameModelTracker {
 public:
  virtual ~FrameModelTracker() = default;
  // Sets the pose the next track() starts from (a prediction or a re-initialisation).
  virtual void setPose(const cv::Mat& gray, const Pose& world_from_cam) = 0;
  // Tracks one frame; `depth` (CV_32F metres) may be empty. Never throws: a ViSP exception is a
  // result with ok == false.
  virtual ModelTrackResult track(const cv::Mat& gray, const cv::Mat& depth) = 0;
};

class VispModelTracker : public FrameModelTracker {
 public:
  // `model_to_world` places the model in the dataset's world frame.
  VispModelTracker(const std::string& model_file, const Pose& model_to_world, const Intrinsics& K, int width, int height,
                   const ModelTrackerOptions& o);
  ~VispModelTracker() override;
  void setPose(const cv::Mat& gray, const Pose& world_from_cam) override;
  ModelTrackResult track(const cv::Mat& gray, const cv::Mat& depth) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace bench
