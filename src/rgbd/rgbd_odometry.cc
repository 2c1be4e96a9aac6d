#include "src/rgbd/rgbd_odometry.h"

#include <algorithm>
#include <chrono>
#include <random>
#include <stdexcept>

namespace bench {
namespace {
double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }
}  // namespace

RgbdOdometry::RgbdOdometry(const Intrinsics& K, RgbdOdometryOptions o, unsigned seed) : K_(K), o_(std::move(o)), seed_(seed) { o_.validate(); }
RgbdOdometry::~RgbdOdometry() = default;

std::shared_ptr<PreparedFrame> RgbdOdometry::prepare(const cv::Mat& gray, const cv::Mat& depth) const {
  const double t0 = now();
  auto f = std::make_shared<PreparedFrame>();
  f->data = makeRgbdFrame(gray, depth, K_, o_.surf, o_.lift);
  f->data.surface = makeDepthSurface(depth, K_, o_.lift.min_depth, o_.lift.max_depth, o_.motion.align);
  f->index = std::make_unique<FeatureIndex>(f->data.features, o_.motion.match);
  f->seconds = now() - t0;
  return f;
}

const FrameRecord& RgbdOdometry::track(double stamp, std::shared_ptr<PreparedFrame> cur) {
  if (!cur || !cur->index) throw std::invalid_argument("RgbdOdometry::track: a frame from prepare() is needed");
  const FrameRecord& rec = trackFrame(stamp, cur);
  cur->data.surface.keepSamplesOnly();  // from now on at most a reference (a keyframe's: 1.8 MB less a VGA frame)
  return rec;
}

const FrameRecord& RgbdOdometry::trackFrame(double stamp, const std::shared_ptr<const PreparedFrame>& cur) {
  const std::size_t idx = frames_.size();
  frames_.emplace_back();
  FrameRecord& rec = frames_.back();
  rec.stamp = stamp;
  ++stats_.frames;
  stats_.features_s += cur->seconds;

  if (last_ < 0) {  // the first frame with depth anchors the world
    if (cur->data.valid < o_.motion.min_inliers) {
      rec.failure = "too few keypoints with valid depth (" + std::to_string(cur->data.valid) + ")";
      ++stats_.lost;
      return rec;
    }
    rec.status = FrameStatus::Tracked;
    rec.world_from_cam = Pose::Identity();
    last_ = static_cast<int>(idx);
    anchors_.push_back(last_);
    prev_ = cur;
    addKeyframe(idx, cur);
    return frames_[idx];
  }

  const double t0 = now();
  const MotionResult m = estimateMotion(prev_->data, *prev_->index, cur->data, *cur->index, K_, o_.motion, seed_ + static_cast<unsigned>(idx));
  stats_.motion_s += now() - t0;
  if (m.ok) {
    countMotion(m);
    const Pose T_prev_cur = inverseRigid(m.T_cur_ref);
    rec.world_from_cam = frames_[static_cast<std::size_t>(last_)].world_from_cam * T_prev_cur;
    rec.status = FrameStatus::Tracked;
    rec.inliers = m.inliers;
    edges_.push_back({last_, static_cast<int>(idx), T_prev_cur, static_cast<double>(m.inliers)});
    pending_ = {-1, {}};
    if (keyframes_.back().frame == static_cast<std::size_t>(last_)) pending_ = {static_cast<int>(keyframes_.size()) - 1, m.inlier_matches};
  } else if (!relocalise(idx, *cur, rec)) {
    rec.failure = "lost: " + m.failure;
    ++stats_.lost;
    return rec;  // the next frame is matched against the last tracked one again
  }
  last_ = static_cast<int>(idx);

  // A new keyframe when the camera moved enough since the last one.
  const Pose rel = relativePose(frames_[keyframes_.back().frame].world_from_cam, rec.world_from_cam);
  const bool moved = rel.block<3, 1>(0, 3).norm() > o_.keyframe_translation ||
                     rotationAngle(rel.block<3, 3>(0, 0)) * 180.0 / M_PI > o_.keyframe_rotation_deg ||
                     static_cast<int>(idx - keyframes_.back().frame) >= o_.keyframe_max_gap;
  prev_ = cur;
  if (moved) addKeyframe(idx, cur);
  return frames_[idx];
}

bool RgbdOdometry::relocalise(std::size_t idx, const Indexed& cur, FrameRecord& rec) {
  const double t0 = now();
  for (auto it = keyframes_.rbegin(); it != keyframes_.rend() && it - keyframes_.rbegin() < std::max(1, o_.loop_k); ++it) {
    const MotionResult m = estimateMotion(it->f->data, *it->f->index, cur.data, *cur.index, K_, o_.motion, seed_ + static_cast<unsigned>(idx) * 31u);
    if (!m.ok) continue;
    countMotion(m);
    const Pose T_kf_cur = inverseRigid(m.T_cur_ref);
    rec.world_from_cam = frames_[it->frame].world_from_cam * T_kf_cur;
    rec.status = FrameStatus::Tracked;
    rec.inliers = m.inliers;
    edges_.push_back({static_cast<int>(it->frame), static_cast<int>(idx), T_kf_cur, static_cast<double>(m.inliers)});
    pending_ = {static_cast<int>(keyframes_.rend() - it) - 1, m.inlier_matches};
    ++stats_.relocalised;
    stats_.loops_s += now() - t0;
    return true;
  }
  stats_.loops_s += now() - t0;
  return false;
}

void RgbdOdometry::addKeyframe(std::size_t idx, std::shared_ptr<const Indexed> f) {
  frames_[idx].keyframe = true;
  ++stats_.keyframes;
  const int kf_index = static_cast<int>(keyframes_.size());
  if (pending_.first >= 0) links_.push_back({pending_.first, kf_index, std::move(pending_.second)});
  pending_ = {-1, {}};
  const double t0 = now();
  // Small loop closures: the previous K keyframes (the newest is usually the odometry's
  // reference already, so skipped when it is the previous frame) and a few random earlier ones.
  std::vector<std::size_t> candidates;
  const std::size_t nk = keyframes_.size();
  for (std::size_t k = 0; k < nk && static_cast<int>(k) < o_.loop_k; ++k) {
    const std::size_t j = nk - 1 - k;
    if (keyframes_[j].frame + 1 == idx) continue;
    candidates.push_back(j);
  }
  if (o_.random_loops > 0 && nk > static_cast<std::size_t>(o_.loop_k)) {
    std::mt19937 rng(seed_ + static_cast<unsigned>(idx));
    std::uniform_int_distribution<std::size_t> U(0, nk - 1 - static_cast<std::size_t>(o_.loop_k));
    for (int r = 0; r < o_.random_loops; ++r) candidates.push_back(U(rng));
  }
  for (std::size_t j : candidates) {
    ++stats_.loop_attempts;
    const Keyframe& kf = keyframes_[j];
    const MotionResult m = estimateMotion(kf.f->data, *kf.f->index, f->data, *f->index, K_, o_.motion, seed_ + static_cast<unsigned>(idx * 131 + j));
    if (!m.ok) continue;
    countMotion(m);
    edges_.push_back({static_cast<int>(kf.frame), static_cast<int>(idx), inverseRigid(m.T_cur_ref), static_cast<double>(m.inliers)});
    links_.push_back({static_cast<int>(j), kf_index, m.inlier_matches});
    ++stats_.loop_edges;
  }
  stats_.loops_s += now() - t0;
  keyframes_.push_back({idx, std::move(f)});
  if (o_.optimise_every > 0 && ++since_opt_ >= o_.optimise_every) {
    optimise();
    since_opt_ = 0;
  }
}

void RgbdOdometry::resetPose(const Pose& world_from_cam) {
  if (last_ < 0) throw std::logic_error("resetPose before any frame was tracked");
  FrameRecord& rec = frames_[static_cast<std::size_t>(last_)];
  rec.world_from_cam = world_from_cam;
  rec.status = FrameStatus::Anchored;
  anchors_.push_back(last_);
  ++stats_.resets;
}

void RgbdOdometry::optimise() {
  if (edges_.empty()) return;
  const double t0 = now();
  std::vector<Pose> poses(frames_.size());
  for (std::size_t i = 0; i < frames_.size(); ++i) poses[i] = frames_[i].world_from_cam;
  optimisePoseGraph(poses, edges_, anchors_, o_.graph);
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].status != FrameStatus::Lost) frames_[i].world_from_cam = poses[i];
  ++stats_.optimisations;
  stats_.optimisation_s += now() - t0;
}

RgbdOdometry::KeyframeProblem RgbdOdometry::keyframeProblem() const {
  KeyframeProblem p;
  for (const Keyframe& k : keyframes_) {
    p.poses.push_back(frames_[k.frame].world_from_cam);
    p.frames.push_back(&k.f->data);
    p.fixed.push_back(std::find(anchors_.begin(), anchors_.end(), static_cast<int>(k.frame)) != anchors_.end() ? 1 : 0);
  }
  p.options = o_.ba;
  p.options.threads = o_.graph.threads;
  return p;
}

void RgbdOdometry::finish() {
  optimise();
  if (!o_.keyframe_ba || keyframes_.size() < 2) return;
  const double t0 = now();
  KeyframeProblem p = keyframeProblem();
  std::vector<Pose>& poses = p.poses;
  stats_.ba = adjustKeyframes(poses, p.frames, links_, p.fixed, K_, p.options);
  // The other frames follow their edges, with the keyframes held where the adjustment put them.
  std::vector<Pose> all(frames_.size());
  for (std::size_t i = 0; i < frames_.size(); ++i) all[i] = frames_[i].world_from_cam;
  std::vector<int> held = anchors_;
  for (std::size_t k = 0; k < keyframes_.size(); ++k) {
    all[keyframes_[k].frame] = poses[k];
    held.push_back(static_cast<int>(keyframes_[k].frame));
  }
  optimisePoseGraph(all, edges_, held, o_.graph);
  for (std::size_t i = 0; i < frames_.size(); ++i)
    if (frames_[i].status != FrameStatus::Lost) frames_[i].world_from_cam = all[i];
  stats_.ba_s += now() - t0;
}

DepthOffsetEstimate RgbdOdometry::estimateDepthOffset(const std::vector<cv::Mat>& raw_depth, const DepthRegistration& start,
                                                      const DepthOffsetSearch& s) const {
  if (raw_depth.size() != keyframes_.size())
    throw std::invalid_argument("estimateDepthOffset: " + std::to_string(raw_depth.size()) + " depth maps for " + std::to_string(keyframes_.size()) +
                                " keyframes");
  KeyframeProblem p = keyframeProblem();
  if (stats_.ba.adjusted && o_.ba.estimate_noise) {  // the noise the pass's adjustment measured
    p.options.pixel_sigma = stats_.ba.pixel_sigma;
    p.options.depth_sigma = stats_.ba.depth_sigma;
  }
  return bench::estimateDepthOffset(p.poses, p.frames, raw_depth, links_, p.fixed, K_, p.options, o_.lift, start, s);
}

}  // namespace bench
