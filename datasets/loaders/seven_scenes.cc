// Microsoft 7-Scenes sequence folder: frame-NNNNNN.color.{png,jpg}, frame-NNNNNN.depth.png
// (16-bit millimetres, 0 or 65535 = no reading), frame-NNNNNN.pose.txt (4x4 camera-to-world).
// Intrinsics: camera-intrinsics.txt when present, else the dataset's published 585/585/320/240.
// No timestamps: frame i is at i/30 s.
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/util/error.h"

namespace bench {

Dataset loadSevenScenes(const DatasetSpec& spec) {
  namespace fs = std::filesystem;
  Dataset d;
  d.root = spec.path;
  std::vector<std::string> colors = listFiles(spec.path, ".color.png");
  if (colors.empty()) colors = listFiles(spec.path, ".color.jpg");
  d.depth_format = DepthFormat::Png16;
  d.depth_scale = 1.0 / 1000.0;
  for (const std::string& c : colors) {
    const std::string name = fs::path(c).filename().string();  // frame-000123.color.jpg
    const std::string stem = name.substr(0, name.find(".color."));
    Frame f;
    try {
      f.id = std::stoul(stem.substr(stem.find('-') + 1));
    } catch (const std::exception&) {
      throw fileError(c, 0, "frame file name has no frame number (frame-NNNNNN.color.*)");
    }
    f.stamp = static_cast<double>(f.id) / 30.0;
    if (f.id > 100000000) throw fileError(c, 0, "frame number " + std::to_string(f.id) + " is out of range");
    f.image = c;
    const fs::path depth = fs::path(spec.path) / (stem + ".depth.png");
    if (fs::exists(depth)) f.depth = depth.string();
    const fs::path pose = fs::path(spec.path) / (stem + ".pose.txt");
    if (fs::exists(pose)) {
      const Pose p = poseFromRows(readNumbers(pose.string(), 16), pose.string());
      // Lost tracking is written as -inf / nan in some sequences: no ground truth for that frame.
      if (p.allFinite()) f.gt = p;
    }
    d.frames.push_back(f);
  }
  sortFramesById(d);  // frame-2 before frame-10, whatever the zero padding
  for (std::size_t i = 1; i < d.frames.size(); ++i)
    if (d.frames[i].id == d.frames[i - 1].id)
      throw fileError(d.frames[i].image, 0, "frame number " + std::to_string(d.frames[i].id) + " is also " + d.frames[i - 1].image);
  const fs::path intr = fs::path(spec.path) / "camera-intrinsics.txt";
  if (fs::exists(intr)) {
    const std::vector<double> v = readNumbers(intr.string(), 9);
    d.K = {v[0], v[4], v[2], v[5], 0, 0};
  } else {
    d.K = {585.0, 585.0, 320.0, 240.0, 0, 0};
  }
  fillImageSize(d);
  return d;
}

}  // namespace bench
