// KITTI odometry: ROOT = dataset/sequences/NN with image_0/ (left grey; image_2/ left colour
// when image_0 is absent), calib.txt ("P0: 12 numbers" ... the rectified 3x4 projections),
// times.txt (seconds, one per image); ground truth at dataset/poses/NN.txt (3x4 row-major
// camera-to-world of the left grey camera, one per image) when present. The images are
// rectified (no distortion). For image_2 the poses are moved to that camera: P2 = K [I | t], so
// x_cam2 = x_cam0 + t and T_world_cam2 = T_world_cam0 * [I | -t].
#include <filesystem>
#include <map>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::map<std::string, std::vector<double>> readCalib(const std::string& path) {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [no, line] : readLines(path, "the calibration", false, false)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) throw fileError(path, no, "expected 'NAME: numbers'");
    std::vector<double> v;
    for (const std::string& f : splitFields(line.substr(colon + 1))) {
      double x;
      if (!parseDouble(f, x) || !std::isfinite(x)) throw fileError(path, no, "'" + clip(f) + "' is not a finite number");
      v.push_back(x);
    }
    out[trim(line.substr(0, colon))] = v;
  }
  return out;
}
}  // namespace

Dataset loadKitti(const DatasetSpec& spec) {
  const fs::path seq(spec.path);
  const std::string cam = fs::is_directory(seq / "image_0") ? "0" : fs::is_directory(seq / "image_2") ? "2" : "";
  if (cam.empty()) throw fileError(spec.path, 0, "missing: a KITTI odometry sequence has image_0/ (or image_2/)");
  const std::string calib = (seq / "calib.txt").string();
  if (!fs::exists(calib)) throw fileError(calib, 0, "missing: a KITTI odometry sequence has calib.txt");
  const auto cal = readCalib(calib);
  const auto P = cal.find("P" + cam);
  if (P == cal.end() || P->second.size() != 12) throw fileError(calib, 0, "no P" + cam + " with 12 numbers (the camera's 3x4 projection)");
  const std::vector<double>& p = P->second;
  Dataset d;
  d.root = spec.path;
  d.K = {p[0], p[5], p[2], p[6], 0, 0};
  if (!(d.K.fx > 0 && d.K.fy > 0)) throw fileError(calib, 0, "P" + cam + " has no positive focal length");
  const Vec3 t((p[3] - d.K.cx * p[11]) / d.K.fx, (p[7] - d.K.cy * p[11]) / d.K.fy, p[11]);
  std::vector<std::string> images = listFiles((seq / ("image_" + cam)).string(), ".png");
  const std::string times = (seq / "times.txt").string();
  if (!fs::exists(times)) throw fileError(times, 0, "missing: a KITTI odometry sequence has times.txt");
  std::vector<double> stamps;
  for (const auto& [no, line] : readLines(times, "the times", false, false)) {
    double s;
    if (!parseDouble(line, s) || !std::isfinite(s)) throw fileError(times, no, "expected one time in seconds");
    if (!stamps.empty() && s <= stamps.back()) throw fileError(times, no, "times are not increasing");
    stamps.push_back(s);
  }
  if (stamps.size() != images.size())
    throw fileError(times, 0, std::to_string(stamps.size()) + " times for " + std::to_string(images.size()) + " images in image_" + cam);
  const fs::path poses = seq.parent_path().parent_path() / "poses" / (seq.filename().string() + ".txt");
  Trajectory gt;
  if (fs::exists(poses)) {
    gt = readKitti(poses.string());
    if (gt.size() != images.size())
      throw fileError(poses.string(), 0, std::to_string(gt.size()) + " poses for " + std::to_string(images.size()) + " images");
    Pose cam0_to_cam = Pose::Identity();
    cam0_to_cam.block<3, 1>(0, 3) = -t;
    for (Pose& q : gt.poses) q = q * cam0_to_cam;
  }
  for (std::size_t i = 0; i < images.size(); ++i) {
    Frame f;
    f.id = i;
    f.stamp = stamps[i];
    f.image = images[i];
    if (!gt.empty()) f.gt = gt.poses[i];
    d.frames.push_back(f);
  }
  fillImageSize(d);
  return d;
}

}  // namespace bench
