// ETH3D / COLMAP text ground truth: ROOT/images/<name> and the model's cameras.txt and
// images.txt in ROOT/dslr_calibration_undistorted/ (or ROOT/dslr_calibration_jpg/, or ROOT itself).
// Frames are the images of images.txt in name order; frame i is at i seconds.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::map<long long, Intrinsics> readCameras(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open COLMAP cameras file");
  std::map<long long, Intrinsics> cams;
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    const auto f = splitFields(t);
    long long id;
    double w, h;
    if (f.size() < 7 || !parseLong(f[0], id) || !parseDouble(f[2], w) || !parseDouble(f[3], h))
      throw fileError(path, no, "expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]");
    std::vector<double> p;
    for (std::size_t i = 4; i < f.size(); ++i) {
      double x;
      if (!parseDouble(f[i], x)) throw fileError(path, no, "'" + f[i] + "' is not a number");
      p.push_back(x);
    }
    const std::string& model = f[1];
    Intrinsics K;
    K.width = static_cast<int>(w);
    K.height = static_cast<int>(h);
    if (model == "SIMPLE_PINHOLE" || model == "SIMPLE_RADIAL" || model == "RADIAL" || model == "SIMPLE_RADIAL_FISHEYE" ||
        model == "RADIAL_FISHEYE") {
      K.fx = K.fy = p[0];
      K.cx = p[1];
      K.cy = p[2];
    } else if (p.size() >= 4) {
      K.fx = p[0];
      K.fy = p[1];
      K.cx = p[2];
      K.cy = p[3];
    } else {
      throw fileError(path, no, "camera model '" + model + "' has too few parameters");
    }
    // COLMAP puts the centre of the first pixel at (0.5, 0.5); the harness at (0, 0).
    K.cx -= 0.5;
    K.cy -= 0.5;
    cams[id] = K;
  }
  return cams;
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
  if (calib.empty())
    throw fileError(spec.path, 0, "no COLMAP model (cameras.txt, images.txt) in dslr_calibration_undistorted/ or the root");
  const auto cams = readCameras((fs::path(calib) / "cameras.txt").string());
  // images.txt, read with its camera ids (readColmapImages drops them).
  const std::string images_txt = (fs::path(calib) / "images.txt").string();
  std::ifstream in(images_txt);
  struct Item {
    std::string name;
    Pose c2w;
    long long cam;
  };
  std::vector<Item> items;
  std::string line;
  long no = 0;
  bool points_line = false;
  while (std::getline(in, line)) {
    ++no;
    const std::string t = trim(line);
    if (!t.empty() && t[0] == '#') continue;
    if (points_line) {
      points_line = false;
      continue;
    }
    if (t.empty()) continue;
    const auto f = splitFields(t);
    double q[7];
    long long cam;
    bool ok = f.size() >= 10 && parseLong(f[8], cam);
    for (int i = 0; ok && i < 7; ++i) ok = parseDouble(f[static_cast<std::size_t>(i + 1)], q[i]);
    if (!ok) throw fileError(images_txt, no, "expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME");
    if (!cams.count(cam)) throw fileError(images_txt, no, "camera " + std::to_string(cam) + " is not in cameras.txt");
    const Pose w2c = poseFromQuaternion(Vec3(q[4], q[5], q[6]), q[1], q[2], q[3], q[0]);
    items.push_back({f[9], inverseRigid(w2c), cam});
    points_line = true;
  }
  std::sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.name < b.name; });
  for (std::size_t i = 0; i < items.size(); ++i) {
    Frame f;
    f.id = i;
    f.stamp = static_cast<double>(i);
    f.image = (fs::path(spec.path) / "images" / items[i].name).string();
    f.gt = items[i].c2w;
    d.frames.push_back(f);
  }
  if (!items.empty()) d.K = cams.at(items.front().cam);
  return d;
}

}  // namespace bench
