// ETH3D / COLMAP text ground truth: ROOT/images/<name> and the model's cameras.txt and
// images.txt in ROOT/dslr_calibration_undistorted/ (or ROOT/dslr_calibration_jpg/, or ROOT itself).
// Frames are the images of images.txt in name order; frame i is at i seconds.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/io/colmap_model.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

Intrinsics intrinsicsOf(const ColmapCamera& c, const std::string& path) {
  Intrinsics K;
  K.width = c.width;
  K.height = c.height;
  const auto& p = c.params;
  const bool single = c.model.rfind("SIMPLE_", 0) == 0 || c.model == "RADIAL" || c.model == "RADIAL_FISHEYE";
  if (single && p.size() >= 3) {
    K.fx = K.fy = p[0];
    K.cx = p[1];
    K.cy = p[2];
  } else if (p.size() >= 4) {
    K.fx = p[0];
    K.fy = p[1];
    K.cx = p[2];
    K.cy = p[3];
  } else {
    throw fileError(path, 0, "camera " + std::to_string(c.id) + " (" + c.model + ") has too few parameters");
  }
  // COLMAP puts the centre of the first pixel at (0.5, 0.5); the harness at (0, 0).
  K.cx -= 0.5;
  K.cy -= 0.5;
  return K;
}
}  // namespace

Dataset loadEth3d(const DatasetSpec& spec) {
  Dataset d;
  d.root = spec.path;
  std::string calib;
  for (const char* sub : {"dslr_calibration_undistorted", "dslr_calibration_jpg", "."})
    if (fs::exists(fs::path(spec.path) / sub / "images.txt")) {
      calib = (fs::path(spec.path) / sub).lexically_normal().string();
      break;
    }
  if (calib.empty()) throw fileError(spec.path, 0, "no COLMAP model (cameras.txt, images.txt) in dslr_calibration_undistorted/ or the root");
  const ColmapModel model = readColmapModel(calib);
  const std::string cameras_txt = (fs::path(calib) / "cameras.txt").string();
  struct Item {
    std::string name;
    Pose c2w;
    long cam;
  };
  std::vector<Item> items;
  for (const ColmapImage& im : model.images) items.push_back({im.name, inverseRigid(im.cam_from_world), im.camera_id});
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.name < b.name; });
  for (std::size_t i = 0; i < items.size(); ++i) {
    Frame f;
    f.id = i;
    f.stamp = static_cast<double>(i);
    f.image = (fs::path(spec.path) / "images" / items[i].name).string();
    f.gt = items[i].c2w;
    d.frames.push_back(f);
  }
  if (!items.empty()) {
    const auto cam = std::find_if(model.cameras.begin(), model.cameras.end(), [&](const ColmapCamera& c) { return c.id == items.front().cam; });
    if (cam == model.cameras.end()) throw fileError(cameras_txt, 0, "camera " + std::to_string(items.front().cam) + " is not in cameras.txt");
    d.K = intrinsicsOf(*cam, cameras_txt);
  }
  return d;
}

}  // namespace bench
