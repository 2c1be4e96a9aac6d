#pragma once
// One interface for every dataset: frames with timestamp, colour image, optional depth,
// intrinsics, optional ground-truth pose; optional reference mesh and 3D model.
// Images and depth are read on demand (datasets/images.h); a Dataset itself is small and cheap
// to copy, and light: what its loaders read is text and image headers, never pixels.
#include <optional>
#include <string>
#include <vector>

#include "datasets/perturbation.h"
#include "src/core/camera.h"
#include "src/core/trajectory.h"

namespace bench {

enum class DepthFormat { None, Png16, VispBin };

struct Frame {
  std::size_t id = 0;      // the frame number in the original dataset
  double stamp = 0;        // seconds
  std::string image;       // path
  std::string depth;       // path, empty when the frame has no depth
  std::optional<Pose> gt;  // camera-to-world
  // This frame's own intrinsics (after resize) when they differ from the dataset's, e.g. a set
  // whose images have different sizes; unset: the dataset's K.
  std::optional<Intrinsics> K;
};

struct Dataset {
  std::string name, type, root;
  Intrinsics K;         // after resize
  double resize = 1.0;  // applied to images and depth on load
  DepthFormat depth_format = DepthFormat::None;
  double depth_scale = 0;  // metres per depth unit
  // Lens distortion of the images as stored (OpenCV order k1 k2 p1 p2 [k3]); empty: none. The
  // images are undistorted on load (loadImage, loadGray), so pipelines see a pinhole camera K.
  std::vector<double> distortion;
  // The images and depth are stored upside down for K's camera (ICL-NUIM's fy < 0 convention):
  // they are flipped back on load.
  bool flip_vertical = false;
  // Noise, blur, brightness, depth noise, applied on load (the dropped frames and the lower
  // resolution are already in `frames` and `resize`).
  Perturbation perturb;
  // The image files are not what K describes (resized, distorted, flipped, perturbed): programs
  // that read the files themselves get converted copies (loadImage).
  bool filesNeedConversion() const { return resize != 1.0 || !distortion.empty() || flip_vertical || perturb.changesImages(); }
  // Likewise for the depth files (loadDepth).
  bool depthNeedsConversion() const { return resize != 1.0 || flip_vertical || perturb.changesDepth(); }
  std::vector<Frame> frames;  // after frame range and stride
  // Full ground-truth trajectory at its own rate (e.g. TUM motion capture at 100 Hz); when empty,
  // the per-frame poses are the ground truth.
  Trajectory ground_truth;
  std::string reference_mesh;              // optional: PLY/OBJ mesh of the scene, for C2M
  std::string model;                       // optional: CAO/WRL model, for model-based tracking
  Pose model_to_world = Pose::Identity();  // frame of reference_mesh and model in the world

  bool hasDepth() const { return depth_format != DepthFormat::None; }
  // Ground truth used for evaluation: the full trajectory, or the per-frame poses.
  Trajectory groundTruth() const;
  // Number of selected frames that have a ground-truth pose.
  std::size_t framesWithGroundTruth() const;
  // Intrinsics of frame i (its own, or the dataset's).
  const Intrinsics& intrinsics(std::size_t i) const;
  // True when some frame has intrinsics of its own (pipelines that need one camera refuse it).
  bool perFrameIntrinsics() const;
};

}  // namespace bench
