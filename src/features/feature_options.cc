#include "src/features/feature_options.h"

#include <limits>
#include <stdexcept>

#include "src/util/option_table.h"

namespace bench {

const OptionTable<SurfOptions>& SurfOptions::table() {
  using O = SurfOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .number("hessian_threshold", &O::hessian_threshold, 0, std::numeric_limits<double>::infinity(), false,
                  "SURF: blob response threshold on det(H) of the area-normalised filters (intensities 0..255)")
          .integer("max_keypoints", &O::max_keypoints, 0, kNoMax, "SURF: the strongest keypoints kept per image, spread over an 8x8 grid (0: all)")
          .choice("keep", &O::keep, {"strongest", "largest"},
                  "which keypoints max_keypoints keeps: the strongest, spread over an 8x8 grid; or the largest (coarsest scales first, as "
                  "COLMAP's SIFT)")
          .integer("octaves", &O::octaves, 1, 8, "SURF: scale octaves searched (each doubles the filter sizes)")
          .integer("init_step", &O::init_step, 1, 4, "SURF: sampling step of the first octave", "px")
          .boolean("extended", &O::extended, "SURF: 128-dimensional descriptors instead of 64")
          .boolean("upright", &O::upright, "SURF: no orientation (U-SURF), for cameras that do not roll")
          .boolean("refine_location", &O::refine_location,
                   "SURF: iterate the sub-pixel fit to the neighbouring sample while its offset is above half a sample")
          .choice("upsample", &O::upsample, {"off", "on", "auto"},
                  "SURF: detect on the image doubled in size, as SIFT's first octave (keypoints at half the smallest scale, one octave more); "
                  "auto: when the image at its own size gives fewer keypoints than max_keypoints");
  return t;
}

void SurfOptions::validate() const {
  table().check(*this, "surf: ");
  // Members that are not options (no config sets them): their own ranges.
  if (intervals < 3 || intervals > 8) throw std::invalid_argument("surf: intervals must be 3..8");
  if (grid < 1 || grid > 64) throw std::invalid_argument("surf: grid must be 1..64");
}

const OptionTable<MatchOptions>& MatchOptions::table() {
  using O = MatchOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .number("ratio", &O::ratio, 0, 1, true, "matching: Lowe's ratio test, nearest / second nearest")
          .boolean("mutual", &O::mutual, "matching: keep only matches that are each other's nearest")
          .boolean("laplacian_gating", &O::laplacian_gating, "matching: compare only keypoints with the same sign of the Laplacian")
          .integer("trees", &O::trees, 1, 32, "matching: randomised kd-trees of the FLANN index")
          .integer("checks", &O::checks, 1, kNoMax, "matching: leaves FLANN visits per query");
  return t;
}

void MatchOptions::validate() const { table().check(*this, "matching: "); }

}  // namespace bench
