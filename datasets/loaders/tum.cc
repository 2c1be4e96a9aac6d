// TUM RGB-D layout: rgb.txt, depth.txt, groundtruth.txt ("stamp path" lists; TUM poses), depth
// PNG 16-bit with factor 5000. Intrinsics: the config's, an intrinsics.txt beside the lists
// ("fx fy cx cy"; ETH3D SLAM's calibration.txt is the same), or the published values of the
// freiburg1/2/3 sensors. ETH3D's SLAM datasets are in this layout.
#include <algorithm>
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

struct Entry {
  double stamp;
  std::string path;
};

std::vector<Entry> readList(const std::string& file, const std::string& root) {
  std::vector<Entry> out;
  for (const auto& [no, t] : readLines(file, "file list", false, false)) {
    if (t[0] == '#') continue;  // a comment after spaces
    const auto f = splitFields(t);
    double s;
    if (f.size() < 2 || !parseDouble(f[0], s)) throw fileError(file, no, "expected 'timestamp filename'");
    if (!out.empty() && s < out.back().stamp) throw fileError(file, no, "timestamps are not sorted");
    out.push_back({s, (fs::path(root) / f[1]).string()});
  }
  return out;
}

// Index of the entry nearest to stamp within max_diff, or -1.
long nearestEntry(const std::vector<double>& stamps, double s, double max_diff) {
  auto it = std::lower_bound(stamps.begin(), stamps.end(), s);
  long best = -1;
  double bd = max_diff;
  for (auto c : {it - 1, it}) {
    if (c < stamps.begin() || c >= stamps.end()) continue;
    const double d = std::abs(*c - s);
    if (d <= bd) {
      bd = d;
      best = static_cast<long>(c - stamps.begin());
    }
  }
  return best;
}

bool freiburgDefaults(const std::string& root, Intrinsics& K) {
  const std::string name =
      fs::path(root).lexically_normal().filename().string() + fs::path(root).lexically_normal().parent_path().filename().string();
  auto has = [&](const char* s) { return name.find(s) != std::string::npos; };
  if (has("freiburg1"))
    K = {517.3, 516.5, 318.6, 255.3, 640, 480};
  else if (has("freiburg2"))
    K = {520.9, 521.0, 325.1, 249.7, 640, 480};
  else if (has("freiburg3"))
    K = {535.4, 539.2, 320.1, 247.6, 640, 480};
  else
    return false;
  return true;
}
}  // namespace

Dataset loadTum(const DatasetSpec& spec) {
  Dataset d;
  d.root = spec.path;
  const std::string rgb = (fs::path(spec.path) / "rgb.txt").string();
  if (!fs::exists(rgb)) throw fileError(rgb, 0, "missing: a TUM RGB-D dataset has rgb.txt");
  const std::vector<Entry> images = readList(rgb, spec.path);
  std::vector<Entry> depths;
  const std::string depth = (fs::path(spec.path) / "depth.txt").string();
  if (fs::exists(depth)) {
    depths = readList(depth, spec.path);
    d.depth_format = DepthFormat::Png16;
    d.depth_scale = 1.0 / 5000.0;
  }
  const std::string gt = (fs::path(spec.path) / "groundtruth.txt").string();
  if (fs::exists(gt)) d.ground_truth = readTum(gt);
  std::vector<double> dstamps, gstamps;
  for (const Entry& e : depths) dstamps.push_back(e.stamp);
  gstamps = d.ground_truth.stamps;
  for (std::size_t i = 0; i < images.size(); ++i) {
    Frame f;
    f.id = i;
    f.stamp = images[i].stamp;
    f.image = images[i].path;
    if (!depths.empty()) {
      const long j = nearestEntry(dstamps, f.stamp, spec.max_diff);
      if (j >= 0) f.depth = depths[static_cast<std::size_t>(j)].path;
    }
    if (!gstamps.empty()) {
      const long j = nearestEntry(gstamps, f.stamp, spec.max_diff);
      if (j >= 0) f.gt = d.ground_truth.poses[static_cast<std::size_t>(j)];
    }
    d.frames.push_back(f);
  }
  std::string intr = (fs::path(spec.path) / "intrinsics.txt").string();
  if (!fs::exists(intr)) intr = (fs::path(spec.path) / "calibration.txt").string();
  if (fs::exists(intr)) {
    const auto v = readNumbers(intr, 4);
    d.K.fx = v[0];
    d.K.fy = v[1];
    d.K.cx = v[2];
    d.K.cy = v[3];
  } else {
    freiburgDefaults(spec.path, d.K);
  }
  fillImageSize(d);
  for (const char* mesh : {"mesh.ply", "scene.ply"})
    if (fs::exists(fs::path(spec.path) / mesh)) d.reference_mesh = (fs::path(spec.path) / mesh).string();
  if (fs::exists(fs::path(spec.path) / "doors.cao")) d.model = (fs::path(spec.path) / "doors.cao").string();
  return d;
}

}  // namespace bench
