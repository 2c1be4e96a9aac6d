#include "datasets/loaders/registry.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "src/util/error.h"

namespace bench {

namespace fs = std::filesystem;

namespace {
// The loader of every dataset type (datasets/dataset_types.h names them; Loaders.EveryTypeHasALoader
// checks the two agree). The synthetic corridor is written in TUM's layout.
struct DatasetType {
  const char* name;
  Dataset (*load)(const DatasetSpec&);
};
const std::vector<DatasetType>& datasetTypes() {
  static const std::vector<DatasetType> t = {
      {"tum", loadTum},     {"strecha", loadStrecha},  {"7scenes", loadSevenScenes}, {"eth3d", loadEth3d},      {"euroc", loadEuroc},
      {"kitti", loadKitti}, {"icl-nuim", loadIclNuim}, {"castle", loadCastle},       {"visp-mbt", loadVispMbt}, {"synthetic", loadTum}};
  return t;
}

Dataset (*loaderOf(const std::string& type))(const DatasetSpec&) {
  for (const DatasetType& t : datasetTypes())
    if (type == t.name) return t.load;
  throw Error("unknown dataset type '" + type + "' (" + knownDatasetTypes() + ")");
}
}  // namespace

bool hasDatasetLoader(const std::string& type) {
  for (const DatasetType& t : datasetTypes())
    if (type == t.name) return true;
  return false;
}

Dataset loadDataset(const DatasetSpec& spec) {
  // BENCH_TRACE_LOADS=1: each read said on stderr (how tests see that a run reads a dataset once).
  if (const char* trace = std::getenv("BENCH_TRACE_LOADS"); trace && *trace) std::fprintf(stderr, "bench: dataset '%s' read\n", spec.name.c_str());
  spec.validate();
  if (spec.type != "castle" && spec.type != "synthetic" && !fs::exists(spec.path))
    throw Error("dataset '" + spec.name + "': path '" + spec.path + "' does not exist");
  Dataset d = loaderOf(spec.type)(spec);
  d.name = spec.name;
  d.type = spec.type;
  if (d.frames.empty()) throw Error("dataset '" + spec.name + "': no frames found under '" + d.root + "'");
  // Frame range and stride, by position in the dataset's own order.
  const long n = static_cast<long>(d.frames.size());
  if (spec.first >= n)
    throw Error("dataset '" + spec.name + "': 'frames' starts at " + std::to_string(spec.first) + " but the dataset has " + std::to_string(n) +
                " frames");
  const long last = spec.last < 0 ? n - 1 : std::min(spec.last, n - 1);
  std::vector<Frame> sel;
  for (long i = spec.first; i <= last; i += spec.stride) sel.push_back(d.frames[static_cast<std::size_t>(i)]);
  d.frames = std::move(sel);
  if (spec.perturb.drop_frames > 0) {  // the kept frames keep their stamps: the ground truth still matches
    std::vector<Frame> kept;
    for (std::size_t k : keptFrames(d.frames.size(), spec.perturb)) kept.push_back(d.frames[k]);
    d.frames = std::move(kept);
  }
  if (!d.ground_truth.empty()) {  // keep the ground truth of the selected time span only
    const double t0 = d.frames.front().stamp - spec.max_diff, t1 = d.frames.back().stamp + spec.max_diff;
    std::vector<std::size_t> keep;
    for (std::size_t i = 0; i < d.ground_truth.size(); ++i)
      if (d.ground_truth.stamps[i] >= t0 && d.ground_truth.stamps[i] <= t1) keep.push_back(i);
    d.ground_truth = d.ground_truth.subset(keep);
  }
  if (spec.intrinsics) {
    // One override cannot be right for images that carry intrinsics of their own (another size or
    // camera): it would apply to some images only, silently.
    std::size_t own = 0;
    for (const Frame& f : d.frames) own += f.K.has_value();
    if (own > 0)
      throw Error("dataset '" + spec.name + "': 'intrinsics' overrides one camera, but " + std::to_string(own) + " of the " +
                  std::to_string(d.frames.size()) +
                  " images have intrinsics of their own (another size or camera); leave it out, "
                  "or correct the dataset's camera files");
    d.K.fx = (*spec.intrinsics)[0];
    d.K.fy = (*spec.intrinsics)[1];
    d.K.cx = (*spec.intrinsics)[2];
    d.K.cy = (*spec.intrinsics)[3];
  }
  if (!d.K.valid()) throw Error("dataset '" + spec.name + "': no camera intrinsics known; give 'intrinsics: [fx, fy, cx, cy]' in the config");
  d.resize = spec.resize * spec.perturb.resolution;
  d.K = d.K.scaled(d.resize);
  for (Frame& f : d.frames)
    if (f.K) f.K = f.K->scaled(d.resize);
  d.perturb = spec.perturb;
  if (!spec.reference_mesh.empty()) d.reference_mesh = spec.reference_mesh;
  if (!spec.model.empty()) d.model = spec.model;
  if (spec.model_transform) {
    const auto& m = *spec.model_transform;
    d.model_to_world = poseFromQuaternion(Vec3(m[0], m[1], m[2]), m[3], m[4], m[5], m[6]);
  }
  return d;
}

}  // namespace bench
