// ICL-NUIM, the TUM-compatible release: ROOT (or its one subfolder) holds rgb/N.png, depth/N.png
// (16-bit, factor 5000), associations.txt ("depth_id depth/N.png rgb_id rgb/N.png", ids = frame
// numbers) and the ground truth *.gt.freiburg (TUM lines "id tx ty tz qx qy qz qw", published
// beside the archive). Frame N is at N/30 s. Camera: fx 481.20, |fy| 480.00, cx 319.5, cy 239.5.
//
// The sign of fy: ICL-NUIM's renderer publishes fy = -480 (image rows run against the camera's
// y axis), and users of the TUM-format files differ on whether their images are already upright
// for the freiburg poses. Rather than trust either convention, the loader measures it: it
// back-projects the depth of a few frames with each sign, moves the points by the ground truth
// to a later frame and counts how many land on that frame's depth. The sign the data agrees with
// wins (a flipped one is undone on load by flipping the images and depth upside down); data that
// agrees with neither, or frames too still to tell, is an error.
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/io/image_file.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::string findRoot(const std::string& path) {
  if (fs::exists(fs::path(path) / "associations.txt")) return path;
  std::string found;
  if (fs::is_directory(path))
    for (const auto& e : fs::directory_iterator(path))
      if (e.is_directory() && fs::exists(e.path() / "associations.txt")) {
        if (!found.empty()) throw fileError(path, 0, "more than one ICL-NUIM sequence (associations.txt) below this folder");
        found = e.path().string();
      }
  if (found.empty()) throw fileError(path, 0, "missing: an ICL-NUIM sequence has associations.txt");
  return found;
}

std::string findGroundTruth(const std::string& root, const std::string& path) {
  for (const std::string& dir : {root, path}) {
    for (const std::string& f : listFiles(dir, ".gt.freiburg")) return f;
    if (fs::exists(fs::path(dir) / "groundtruth.txt")) return (fs::path(dir) / "groundtruth.txt").string();
  }
  return "";
}

// Frame i's depth in metres (0: no reading) as loadDepth gives it before anything is applied on
// load: read here from the 16-bit PNG, as the loader reads text and headers only.
struct Depth {
  GreyImage16 raw;
  double scale;
  int cols() const { return raw.width; }
  int rows() const { return raw.height; }
  float at(int x, int y) const {
    const std::uint16_t v = raw.at(x, y);
    return v == 65535 ? 0.0f : static_cast<float>(v) * static_cast<float>(scale);  // saturated: no reading, as loadDepth
  }
};
Depth depthOf(const Dataset& d, std::size_t i) {
  Depth z{readGreyPng16(d.frames[i].depth), d.depth_scale};
  if (z.cols() != d.K.width || z.rows() != d.K.height)
    throw fileError(d.frames[i].depth, 0,
                    "depth image is " + std::to_string(z.cols()) + "x" + std::to_string(z.rows()) + " but the colour image is " +
                        std::to_string(d.K.width) + "x" + std::to_string(d.K.height) +
                        ": depth must be registered to the colour camera, pixel for pixel");
  return z;
}

// The share of depth samples of frame i (depth a) that land on frame j's (b) (within 3 %) when the
// image rows run with (sign +1) or against (-1) the camera's y axis; -1 when too few land in view.
double agreement(const Dataset& d, std::size_t i, std::size_t j, const Depth& a, const Depth& b, int sign) {
  const Pose T = inverseRigid(*d.frames[j].gt) * *d.frames[i].gt;
  const Intrinsics& K = d.K;
  long seen = 0, agree = 0;
  for (int v = 4; v < a.rows(); v += 8)
    for (int u = 4; u < a.cols(); u += 8) {
      const float z = a.at(u, v);
      if (!(z > 0)) continue;
      const Vec3 p(z * (u - K.cx) / K.fx, sign * z * (v - K.cy) / K.fy, z);
      const Vec3 q = T.block<3, 3>(0, 0) * p + T.block<3, 1>(0, 3);
      if (!(q.z() > 0.05)) continue;
      const double uj = K.fx * q.x() / q.z() + K.cx, vj = sign * K.fy * q.y() / q.z() + K.cy;
      const int x = static_cast<int>(std::lround(uj)), y = static_cast<int>(std::lround(vj));
      if (x < 0 || y < 0 || x >= b.cols() || y >= b.rows()) continue;
      const float zb = b.at(x, y);
      if (!(zb > 0)) continue;
      ++seen;
      agree += std::abs(zb - q.z()) < 0.03 * q.z();
    }
  return seen < 50 ? -1.0 : static_cast<double>(agree) / static_cast<double>(seen);
}

// Pairs of frames with ground truth that moved enough (> 5 cm or > 3 deg) for the test to tell.
std::vector<std::pair<std::size_t, std::size_t>> testPairs(const Dataset& d) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  const std::size_t n = d.frames.size();
  for (std::size_t k = 0; k < 4 && n > 1; ++k) {
    const std::size_t i = k * (n - 1) / 4;
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!d.frames[i].gt || !d.frames[j].gt) continue;
      const Pose T = inverseRigid(*d.frames[j].gt) * *d.frames[i].gt;
      if (T.block<3, 1>(0, 3).norm() > 0.05 || rotationAngle(T.block<3, 3>(0, 0)) > 3.0 * M_PI / 180) {
        out.push_back({i, j});
        break;
      }
    }
  }
  return out;
}
}  // namespace

Dataset loadIclNuim(const DatasetSpec& spec) {
  const std::string root = findRoot(spec.path);
  const std::string assoc = (fs::path(root) / "associations.txt").string();
  Dataset d;
  d.root = root;
  d.K = {481.20, 480.00, 319.5, 239.5, 640, 480};
  d.depth_format = DepthFormat::Png16;
  d.depth_scale = 1.0 / 5000.0;
  const std::string gt_file = findGroundTruth(root, spec.path);
  Trajectory gt;
  if (!gt_file.empty()) {
    gt = readTum(gt_file);  // stamps are frame numbers here
    for (double& s : gt.stamps) s /= 30.0;
    d.ground_truth = gt;
  }
  for (const auto& [no, line] : readLines(assoc, "the associations", false, false)) {
    const std::vector<std::string> f = splitFields(line);
    double depth_id, rgb_id;
    if (f.size() != 4 || !parseDouble(f[0], depth_id) || !parseDouble(f[2], rgb_id))
      throw fileError(assoc, no, "expected 'depth_id depth/N.png rgb_id rgb/N.png'");
    if (depth_id != rgb_id) throw fileError(assoc, no, "depth and colour of one line are different frames");
    Frame fr;
    fr.id = static_cast<std::size_t>(rgb_id);
    fr.stamp = rgb_id / 30.0;
    fr.image = (fs::path(root) / f[3]).string();
    fr.depth = (fs::path(root) / f[1]).string();
    if (!d.frames.empty() && fr.stamp <= d.frames.back().stamp) throw fileError(assoc, no, "frame numbers are not increasing");
    for (std::size_t k = 0; k < gt.size(); ++k)
      if (std::abs(gt.stamps[k] - fr.stamp) < 1e-6) fr.gt = gt.poses[k];
    d.frames.push_back(fr);
  }
  if (d.frames.empty() || gt.empty()) return d;
  // The camera convention, measured (see above).
  const auto pairs = testPairs(d);
  double up = 0, flipped = 0;
  int counted = 0;
  for (const auto& [i, j] : pairs) {
    const Depth zi = depthOf(d, i), zj = depthOf(d, j);  // decoded once for both conventions
    const double a = agreement(d, i, j, zi, zj, 1), b = agreement(d, i, j, zi, zj, -1);
    if (a < 0 || b < 0) continue;
    up += a;
    flipped += b;
    ++counted;
  }
  if (counted == 0) throw fileError(gt_file, 0, "cannot tell the camera convention (image rows with or against y): no frames that moved and overlap");
  up /= counted;
  flipped /= counted;
  const double best = std::max(up, flipped);
  // A scene symmetric about its horizon agrees with both in part (the synthetic corridor: 100 %
  // against 52 %); one convention must clearly win.
  if (best < 0.6 || best - std::min(up, flipped) < 0.25)
    throw fileError(gt_file, 0,
                    "depth and ground truth agree with neither camera convention (" + fixed(100 * up, 0) + " % upright, " + fixed(100 * flipped, 0) +
                        " % flipped of the depth lands where the poses say): wrong ground-truth file?");
  d.flip_vertical = flipped > up;
  return d;
}

}  // namespace bench
