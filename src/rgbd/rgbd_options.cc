// The RGB-D odometry's options, one row each (key, range, unit, doc), beside their structs
// (src/rgbd/rgbd_options.h), light; the rgbd pipeline's table takes them whole, and each struct's
// validate() is its table's check plus the rules across options.
#include "src/rgbd/rgbd_options.h"

#include <cmath>
#include <stdexcept>

#include "src/util/option_table.h"

namespace bench {

const OptionTable<MotionOptions>& MotionOptions::table() {
  using M = MotionOptions;
  static const OptionTable<M> t = OptionTable<M>()
                                      .number("pnp_px", &M::pnp_px, 0, kInf, true, "PnP RANSAC inlier threshold", "px")
                                      .integer("min_inliers", &M::min_inliers, 6, kNoMax, "a frame's motion needs at least this many PnP inliers")
                                      .part(&M::align, DepthAlignOptions::table());
  return t;
}
const OptionTable<DepthAlignOptions>& DepthAlignOptions::table() {
  using A = DepthAlignOptions;
  static const OptionTable<A> t =
      OptionTable<A>()
          .boolean("depth_align", &A::enabled,
                   "each motion's PnP pose refined with both frames' depth: point-to-plane distances of the reference's depth samples to the "
                   "current frame's surface, with the keypoints' reprojection errors (Gauss-Newton, Huber)")
          .integer("depth_align_step", &A::step, 1, 64, "depth_align: every n-th pixel of the half-resolution depth is a sample")
          .integer("depth_align_iterations", &A::iterations, 1, 100, "depth_align: Gauss-Newton steps at most")
          .number("depth_align_max_diff", &A::max_diff, 0, 1, true, "depth_align: a sample farther than this from the surface is not used", "m")
          .number("depth_align_sigma", &A::depth_sigma, 0, 1, true, "depth_align: a sample's depth noise at 1 m, growing with depth squared", "m");
  return t;
}
const OptionTable<DepthLiftOptions>& DepthLiftOptions::table() {
  using L = DepthLiftOptions;
  static const OptionTable<L> t =
      OptionTable<L>()
          .number("min_depth", &L::min_depth, 0, kInf, false, "depth below this is not used (below max_depth)", "m")
          .number("max_depth", &L::max_depth, 0, kInf, true, "depth beyond this is not used", "m")
          .boolean("bilinear_depth", &L::bilinear, "interpolate depth at a keypoint from its four pixels when they agree");
  return t;
}
const OptionTable<KeyframeBaOptions>& KeyframeBaOptions::table() {
  using B = KeyframeBaOptions;
  static const OptionTable<B> t =
      OptionTable<B>()
          .number("depth_sigma", &B::depth_sigma, 0, kInf, false,
                  "keyframe_ba: depth noise at 1 m, growing with depth squared (0: no depth residuals)", "m")
          .number("pixel_sigma", &B::pixel_sigma, 0, kInf, true, "keyframe_ba: keypoint localisation error", "px")
          .number("ba_huber", &B::huber, 0, kInf, true, "keyframe_ba: Huber scale of the residuals, in sigmas")
          .number(
              "ba_max_initial_px", &B::max_initial_px, 0, kInf, true,
              "keyframe_ba: the first adjustment leaves out observations this far from their landmark's projection (or 3x the median error, if more)",
              "px")
          .number("ba_max_px", &B::max_px, 0, kInf, true, "keyframe_ba: the second adjustment leaves out observations this far after the first", "px")
          .number("ba_max_depth_sigmas", &B::max_depth_sigmas, 0, kInf, true,
                  "keyframe_ba: the second adjustment leaves out depth readings this many sigmas from their landmark after the first")
          .boolean("ba_estimate_noise", &B::estimate_noise,
                   "keyframe_ba: pixel_sigma and depth_sigma measured from the first adjustment's residuals, the second adjustment weighted by them")
          .integer("ba_iterations", &B::iterations, 1, kNoMax, "keyframe_ba: at most this many solver iterations");
  return t;
}
const OptionTable<RgbdOdometryOptions>& RgbdOdometryOptions::table() {
  using D = RgbdOdometryOptions;
  static const OptionTable<D> t =
      OptionTable<D>()
          .part(&D::motion, MotionOptions::table())
          .part(&D::lift, DepthLiftOptions::table())
          .integer("loop_k", &D::loop_k, 0, kNoMax, "previous keyframes each new keyframe is matched with")
          .integer("random_loops", &D::random_loops, 0, kNoMax, "extra random earlier keyframes each new keyframe is matched with")
          .number("keyframe_translation", &D::keyframe_translation, 0, kInf, false, "a new keyframe after this much translation", "m")
          .number("keyframe_rotation_deg", &D::keyframe_rotation_deg, 0, 360, false, "a new keyframe after this much rotation", "deg")
          .integer("keyframe_max_gap", &D::keyframe_max_gap, 1, kNoMax, "a new keyframe after at most this many frames")
          .integer("optimise_every", &D::optimise_every, 0, kNoMax, "new keyframes between pose-graph optimisations (0: only at the end)")
          .boolean("keyframe_ba", &D::keyframe_ba, "after the last frame: bundle adjustment of the keyframes, reprojection plus depth residuals")
          .part(&D::ba, KeyframeBaOptions::table());
  return t;
}
const OptionTable<DepthRegistration>& DepthRegistration::table() {
  using R = DepthRegistration;
  const char* see = " (see depth_offset_x)";
  static const OptionTable<R> t =
      OptionTable<R>()
          .number(
              "depth_offset_x", [](R& r) -> double& { return r.offset.x(); }, -1, 1, false,
              "depth not registered to colour: the depth camera's position right of the colour camera (same orientation and intrinsics); "
              "depth is moved into the colour camera's pixels as it is loaded",
              "m")
          .number(
              "depth_offset_y", [](R& r) -> double& { return r.offset.y(); }, -1, 1, false,
              std::string("the depth camera's position below the colour camera") + see, "m")
          .number(
              "depth_offset_z", [](R& r) -> double& { return r.offset.z(); }, -1, 1, false,
              std::string("the depth camera's position ahead of the colour camera") + see, "m")
          .number("depth_scale", &R::scale, 0, kInf, true, "raw depth readings are taken as depth_scale * reading + depth_shift")
          .number("depth_shift", &R::shift, -kInf, kInf, false, "see depth_scale", "m");
  return t;
}

const OptionTable<DepthOffsetSearch>& DepthOffsetSearch::table() {
  using S = DepthOffsetSearch;
  static const OptionTable<S> t =
      OptionTable<S>()
          .number("depth_offset_range", &S::range, 0, 0.5, true,
                  "estimate_depth_offset: an estimate farther than this (right or down) from the offset its pass used is refused", "m")
          .number("depth_offset_resolution", &S::resolution, 0, kInf, true,
                  "estimate_depth_offset: the passes stop when the estimate moves less than this", "m");
  return t;
}

void DepthAlignOptions::validate() const { table().check(*this, "rgbd: "); }

void DepthLiftOptions::validate() const {
  table().check(*this, "rgbd: ");
  if (!(max_depth > min_depth))
    throw OptionError("max_depth",
                      "rgbd: max_depth must be beyond min_depth (" + optionNumberText(min_depth) + " m), not " + optionNumberText(max_depth));
}

void MotionOptions::validate() const {
  match.validate();
  align.validate();
  table().check(*this, "rgbd: ");
  // Not an option (no config sets it): its own range.
  if (iterations < 10) throw std::invalid_argument("rgbd: iterations must be at least 10");
}

void KeyframeBaOptions::validate() const { table().check(*this, "rgbd: "); }

RgbdOdometryOptions::RgbdOdometryOptions() {
  surf.hessian_threshold = 10;
  surf.octaves = 3;
  surf.init_step = 2;
  surf.upright = true;  // video from a hand-held or robot camera: little roll between frames
  surf.max_keypoints = 600;
  motion.match.brute_force = true;  // a few hundred features per frame: exact search is faster
}

void RgbdOdometryOptions::validate() const {
  surf.validate();
  lift.validate();
  motion.validate();
  ba.validate();
  table().check(*this, "rgbd: ");
}

void DepthRegistration::validate() const {
  table().check(*this, "depth registration: ");
  if (!offset.allFinite() || offset.norm() > 1)
    throw OptionError("depth_offset_x", "depth registration: the depth camera's offset must be within 1 m (depth_offset_x, _y, _z)");
  if (!std::isfinite(scale)) throw OptionError("depth_scale", "depth registration: depth_scale must be a number");
  if (!std::isfinite(shift)) throw OptionError("depth_shift", "depth registration: depth_shift must be a number");
}

void DepthOffsetSearch::validate() const {
  table().check(*this, "rgbd: ");
  if (!(resolution <= range)) throw OptionError("depth_offset_resolution", "rgbd: depth_offset_resolution must be at most depth_offset_range");
}

}  // namespace bench
