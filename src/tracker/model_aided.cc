#include "src/tracker/model_aided.h"

#include <chrono>
#include <optional>

#include "src/core/enum_names.h"
#include "src/util/error.h"

namespace bench {
namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

const EnumName<TrackStatus> kStatuses[] = {{TrackStatus::Model, "model-tracked"}, {TrackStatus::Aided, "aided"}, {TrackStatus::Lost, "lost"}};
}  // namespace

std::string toString(TrackStatus s) { return enumName(kStatuses, s); }

ModelAidedTracker::ModelAidedTracker(TrackMode mode, FrameModelTracker* model, RgbdOdometry* vo, LossThresholds t)
    : mode_(mode), model_(model), vo_(vo), t_(t) {
  t_.validate();
  if (mode_ != TrackMode::VoOnly && !model_) throw Error("the " + toString(mode_) + " mode needs a model tracker");
  if (mode_ != TrackMode::ModelOnly && !vo_) throw Error("the " + toString(mode_) + " mode needs the RGB-D odometry");
}

bool ModelAidedTracker::trusted(const ModelTrackResult& r, const Pose* prediction, std::string& why) const {
  char b[160];
  if (!r.ok) {
    why = r.failure.empty() ? "the model tracker failed" : r.failure;
    return false;
  }
  if (r.projection_error_deg > t_.max_projection_error_deg) {
    std::snprintf(b, sizeof b, "projection error %.1f deg > %.1f", r.projection_error_deg, t_.max_projection_error_deg);
    why = b;
    return false;
  }
  if (r.features < t_.min_features) {
    std::snprintf(b, sizeof b, "%d features < %d", r.features, t_.min_features);
    why = b;
    return false;
  }
  if (t_.max_residual > 0 && r.residual > t_.max_residual) {
    std::snprintf(b, sizeof b, "residual %.3g > %.3g", r.residual, t_.max_residual);
    why = b;
    return false;
  }
  if (prediction && t_.max_jump_m > 0) {
    const double jump = (r.world_from_cam.block<3, 1>(0, 3) - prediction->block<3, 1>(0, 3)).norm();
    if (jump > t_.max_jump_m) {
      std::snprintf(b, sizeof b, "pose %.2f m from the odometry's prediction > %.2f", jump, t_.max_jump_m);
      why = b;
      return false;
    }
  }
  return true;
}

const TrackedFrame& ModelAidedTracker::start(double stamp, const cv::Mat& gray, const cv::Mat& depth, const Pose& world_from_cam) {
  if (!frames_.empty()) throw Error("ModelAidedTracker::start: already started");
  TrackedFrame f;
  f.stamp = stamp;
  f.status = mode_ == TrackMode::VoOnly ? TrackStatus::Aided : TrackStatus::Model;
  f.world_from_cam = world_from_cam;
  if (vo_) {
    const double t0 = now();
    if (vo_->track(stamp, gray, depth).status != FrameStatus::Lost) {
      vo_->resetPose(world_from_cam);  // the odometry continues in the model's frame
      vo_anchored_ = true;
    }
    stats_.vo_s += now() - t0;
  }
  if (model_) {
    const double t0 = now();
    model_->setPose(gray, world_from_cam);
    stats_.model_s += now() - t0;
  }
  last_good_ = world_from_cam;
  vo_index_.push_back(vo_ ? vo_->lastTracked() : -1);
  frames_.push_back(f);
  ++stats_.frames;
  (f.status == TrackStatus::Model ? stats_.model : stats_.aided)++;
  return frames_.back();
}

const TrackedFrame& ModelAidedTracker::step(double stamp, const cv::Mat& gray, const cv::Mat& depth) {
  if (frames_.empty()) throw Error("ModelAidedTracker::step before start");
  const TrackStatus before = frames_.back().status;
  TrackedFrame f;
  f.stamp = stamp;
  // Odometry first: its pose is the prediction and the fallback.
  bool vo_ok = false;
  Pose vo_pose = Pose::Identity();
  if (vo_) {
    const double t0 = now();
    const FrameRecord& r = vo_->track(stamp, gray, depth);
    stats_.vo_s += now() - t0;
    vo_ok = r.status != FrameStatus::Lost;
    vo_pose = r.world_from_cam;
    if (vo_ok && !vo_anchored_) {
      // The odometry started without a known pose (its first frames had no depth): its poses are
      // in its own frame until a pose is known for one of them.
      if (mode_ == TrackMode::VoOnly) {
        vo_->resetPose(frames_.back().status != TrackStatus::Lost ? frames_.back().world_from_cam : last_good_);
        vo_anchored_ = true;
        vo_pose = vo_->frames()[static_cast<std::size_t>(vo_->lastTracked())].world_from_cam;
      } else {
        vo_ok = false;
      }
    }
  }
  bool model_ok = false;
  if (model_) {
    const double t0 = now();
    // The prediction: the odometry's pose when it has one; else the last trusted pose, so a
    // tracker that went astray starts again from where the model was last seen.
    if (vo_ok)
      model_->setPose(gray, vo_pose);
    else if (before != TrackStatus::Model)
      model_->setPose(gray, last_good_);
    const ModelTrackResult r = model_->track(gray, depth);
    stats_.model_s += now() - t0;
    f.projection_error_deg = r.ok ? r.projection_error_deg : -1;
    f.features = r.features;
    f.residual = r.residual;
    model_ok = trusted(r, vo_ok ? &vo_pose : nullptr, f.why);
    if (model_ok) {
      f.status = TrackStatus::Model;
      f.world_from_cam = r.world_from_cam;
      last_good_ = r.world_from_cam;
      if (vo_) {
        if (vo_->lastTracked() >= 0 && vo_->frames().back().status != FrameStatus::Lost) {  // correct the odometry at the model's pose
          vo_anchored_ = true;
          const double t1 = now();
          vo_->resetPose(r.world_from_cam);
          stats_.vo_s += now() - t1;
          ++stats_.resets;
        }
        if (before != TrackStatus::Model) {
          f.corrected = true;
          ++stats_.corrections;
        }
      }
    }
  }
  if (!model_ok) {
    if (vo_ok) {
      f.status = TrackStatus::Aided;
      f.world_from_cam = vo_pose;
    } else {
      f.status = TrackStatus::Lost;
      if (f.why.empty()) f.why = "the odometry lost the frame";
    }
    if (before == TrackStatus::Model && mode_ != TrackMode::VoOnly) ++stats_.losses;
  }
  vo_index_.push_back(vo_ && vo_ok ? vo_->lastTracked() : -1);
  frames_.push_back(f);
  ++stats_.frames;
  if (f.status == TrackStatus::Model)
    ++stats_.model;
  else if (f.status == TrackStatus::Aided)
    ++stats_.aided;
  else
    ++stats_.lost;
  return frames_.back();
}

void ModelAidedTracker::finish() {
  if (!vo_) return;
  const double t0 = now();
  vo_->optimise();
  stats_.vo_s += now() - t0;
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    if (frames_[i].status != TrackStatus::Aided || vo_index_[i] < 0) continue;
    const FrameRecord& r = vo_->frames()[static_cast<std::size_t>(vo_index_[i])];
    if (r.status != FrameStatus::Lost) frames_[i].world_from_cam = r.world_from_cam;
  }
}

}  // namespace bench
