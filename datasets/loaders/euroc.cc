// EuRoC MAV, ASL layout: ROOT/mav0/cam0/data.csv ("timestamp [ns],filename") with the images in
// cam0/data/, cam0/sensor.yaml (intrinsics fu fv cu cv, radial-tangential distortion, T_BS: the
// camera in the body frame), state_groundtruth_estimate0/data.csv (the body's pose in the world,
// 200 Hz, timestamps in ns) and its sensor.yaml (T_BS of the estimate's frame, identity in the
// published sequences). The ground truth is the body's: every pose becomes the camera's,
// T_world_cam = T_world_est * inv(T_BS_est) * T_BS_cam0. Images are undistorted on load.
// ROOT may be the sequence folder (holding mav0/) or mav0/ itself.
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/io/yaml_reader.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

struct SensorYaml {
  Pose T_BS = Pose::Identity();
  std::vector<double> intrinsics, distortion, resolution;
  std::string model, distortion_model;
};

// EuRoC's sensor.yaml files start with OpenCV's "%YAML:1.0", which is not a YAML directive.
SensorYaml readSensorYaml(const std::string& path) {
  std::string text = readFile(path);
  if (startsWith(text, "%YAML:")) text = "#" + text;
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw fileError(path, e.mark.line + 1, "not valid YAML: " + e.msg);
  }
  const YamlReader r(root, path, "");
  SensorYaml s;
  if (r.has("T_BS")) {
    const YamlReader t = r.child("T_BS");
    const std::vector<double> v = t.numbers("data");
    if (v.size() != 16) t.fail("data", "T_BS must hold 16 numbers (4x4 row-major)");
    s.T_BS = poseFromRows(v, path);
  }
  if (r.has("intrinsics")) s.intrinsics = r.numbers("intrinsics");
  if (r.has("distortion_coefficients")) s.distortion = r.numbers("distortion_coefficients");
  if (r.has("resolution")) s.resolution = r.numbers("resolution");
  s.model = r.text("camera_model", "");
  s.distortion_model = r.text("distortion_model", "");
  return s;
}
}  // namespace

Dataset loadEuroc(const DatasetSpec& spec) {
  fs::path mav = fs::path(spec.path) / "mav0";
  if (!fs::is_directory(mav)) mav = fs::path(spec.path);
  const fs::path cam = mav / "cam0";
  const std::string list = (cam / "data.csv").string();
  if (!fs::exists(list)) throw fileError(list, 0, "missing: an EuRoC sequence has mav0/cam0/data.csv");
  const std::string sensor = (cam / "sensor.yaml").string();
  if (!fs::exists(sensor)) throw fileError(sensor, 0, "missing: the camera's intrinsics and T_BS are in mav0/cam0/sensor.yaml");
  const SensorYaml s = readSensorYaml(sensor);
  if (!s.model.empty() && s.model != "pinhole") throw fileError(sensor, 0, "camera_model '" + s.model + "': only pinhole is read");
  if (s.intrinsics.size() != 4) throw fileError(sensor, 0, "intrinsics must be [fu, fv, cu, cv]");
  if (s.resolution.size() != 2) throw fileError(sensor, 0, "resolution must be [width, height]");
  Dataset d;
  d.root = spec.path;
  d.K = {s.intrinsics[0], s.intrinsics[1], s.intrinsics[2], s.intrinsics[3], static_cast<int>(s.resolution[0]), static_cast<int>(s.resolution[1])};
  if (!s.distortion.empty()) {
    if (s.distortion_model != "radial-tangential")
      throw fileError(sensor, 0, "distortion_model '" + s.distortion_model + "': only radial-tangential is undistorted here");
    if (s.distortion.size() != 4 && s.distortion.size() != 5) throw fileError(sensor, 0, "distortion_coefficients must be [k1, k2, p1, p2]");
    d.distortion = s.distortion;
  }
  for (const auto& [no, line] : readLines(list, "the image list", false, false)) {
    const std::vector<std::string> f = splitFields(line, true);
    long long ns;
    if (f.size() != 2 || !parseLong(f[0], ns) || ns < 0) throw fileError(list, no, "expected 'timestamp [ns],filename'");
    Frame fr;
    fr.id = d.frames.size();
    fr.stamp = static_cast<double>(ns) * 1e-9;
    fr.image = (cam / "data" / f[1]).string();
    if (!d.frames.empty() && fr.stamp <= d.frames.back().stamp) throw fileError(list, no, "timestamps are not increasing");
    d.frames.push_back(fr);
  }
  const fs::path gt_dir = mav / "state_groundtruth_estimate0";
  const std::string gt = (gt_dir / "data.csv").string();
  if (fs::exists(gt)) {
    Pose est_in_body = Pose::Identity();
    if (fs::exists(gt_dir / "sensor.yaml")) est_in_body = readSensorYaml((gt_dir / "sensor.yaml").string()).T_BS;
    const Pose est_to_cam = inverseRigid(est_in_body) * s.T_BS;
    Trajectory t = readEuroc(gt);
    for (Pose& p : t.poses) p = p * est_to_cam;
    d.ground_truth = t;
    std::size_t j = 0;
    for (Frame& f : d.frames) {  // the nearest ground-truth pose within max_diff
      while (j + 1 < t.size() && t.stamps[j + 1] <= f.stamp) ++j;
      std::size_t best = j;
      if (j + 1 < t.size() && std::abs(t.stamps[j + 1] - f.stamp) < std::abs(t.stamps[j] - f.stamp)) best = j + 1;
      if (t.size() > 0 && std::abs(t.stamps[best] - f.stamp) <= spec.max_diff) f.gt = t.poses[best];
    }
  }
  return d;
}

}  // namespace bench
