#include "pipelines/rgbd/rgbd_options.h"

#include <algorithm>
#include <functional>
#include <stdexcept>

#include "src/util/option_table.h"

namespace bench {

const OptionTable<FusionOptions>& FusionOptions::table() {
  using F = FusionOptions;
  static const OptionTable<F> t = OptionTable<F>()
                                      .number("voxel", &F::voxel, 0, kInf, true, "voxel size of the fused cloud", "m")
                                      .integer("pixel_step", &F::pixel_step, 1, kNoMax, "fusion: every n-th pixel of a keyframe's depth", "px")
                                      .boolean("outlier_removal", &F::outlier_removal, "fusion: statistical outlier removal of the fused cloud");
  return t;
}

void FusionOptions::validate() const {
  table().check(*this, "map: ");
  // Not options (the pipeline sets them): their own ranges.
  if (sor_neighbours < 2) throw std::invalid_argument("map: sor_neighbours must be at least 2");
  if (!(max_depth > min_depth)) throw std::invalid_argument("map: max_depth must exceed min_depth");
}

const OptionTable<RgbdOptions>& RgbdOptions::table() {
  using O = RgbdOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .include(SurfOptions::table(), std::function<SurfOptions&(O&)>([](O& o) -> SurfOptions& { return o.odometry.surf; }),
                   {"hessian_threshold", "max_keypoints", "octaves", "init_step", "upright"})
          .include(MatchOptions::table(), std::function<MatchOptions&(O&)>([](O& o) -> MatchOptions& { return o.odometry.motion.match; }), {"ratio"})
          .choice("matcher", &O::matcher, {"brute", "flann"}, "exact nearest neighbours (brute) or FLANN's kd-trees")
          .part(&O::odometry, RgbdOdometryOptions::table())
          .part(&O::fusion, FusionOptions::table())
          .part(&O::registration, DepthRegistration::table())
          .boolean("estimate_depth_offset", &O::estimate_depth_offset,
                   "estimate the depth camera's offset (right, down) from the data, starting from depth_offset_x/y: a pass over the "
                   "frames, the offset adjusted with the keyframes' landmarks and poses, a pass with it, until it stays put")
          .part(&O::depth_offset_search, DepthOffsetSearch::table())
          .number("map_max_depth", &O::map_max_depth, 0, kInf, false, "fusion: depth beyond this is not fused (0: max_depth, at most 6 m)", "m");
  return t;
}

RgbdOptions RgbdOptions::parse(Params& p) {
  RgbdOptions o;
  table().read(p, o);
  if (o.estimate_depth_offset && !(o.odometry.ba.depth_sigma > 0))
    p.fail("estimate_depth_offset", "estimate_depth_offset: true needs depth residuals (depth_sigma above 0): the offset is found from them");
  RgbdOdometryOptions& d = o.odometry;
  d.motion.match.brute_force = o.matcher == "brute";
  o.fusion.min_depth = d.lift.min_depth;
  o.fusion.max_depth = o.map_max_depth > 0 ? o.map_max_depth : std::min(d.lift.max_depth, 6.0);
  try {
    d.validate();
  } catch (const std::exception& e) {
    p.failCheck(e);
  }
  // The map's depth range is made of other options (max_depth itself is the lift's, checked
  // above): the error names map_max_depth when it set the far end, else min_depth.
  if (!(o.fusion.max_depth > o.fusion.min_depth))
    p.fail(o.map_max_depth > 0 ? "map_max_depth" : "min_depth",
           "the map's depth range is empty: its far end (map_max_depth, else max_depth but at most 6 m: " + optionNumberText(o.fusion.max_depth) +
               " m) must be beyond min_depth (" + optionNumberText(o.fusion.min_depth) + " m)");
  try {
    o.fusion.validate();
    o.registration.validate();
    o.depth_offset_search.validate();
  } catch (const std::exception& e) {
    p.failCheck(e);
  }
  return o;
}

std::string unmetRequirementOf(const RgbdOptions& opts, const Dataset& data) {
  if (!data.hasDepth()) return "dataset '" + data.name + "' has no depth: the rgbd pipeline needs colour and depth frames";
  if (data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own (different sizes or cameras); this pipeline needs one camera";
  return "";
}

}  // namespace bench
