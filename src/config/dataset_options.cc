#include "src/config/dataset_options.h"

#include <filesystem>

#include "datasets/dataset_types.h"
#include "src/core/geometry.h"
#include "src/data/catalog.h"
#include "src/data/data_paths.h"
#include "src/geo/georef.h"
#include "src/util/error.h"
#include "src/util/params.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

constexpr long long kMaxFrames = 1000000000LL;  // frame positions and strides

std::vector<DatasetKey> makeKeys() {
  using R = const YamlReader&;
  using D = DatasetSpec&;
  std::vector<DatasetKey> k;
  k.push_back({"name", "text", "(required)", "letters, digits, _ . + -", "", "the dataset's name in tables and run folders",
               [](R r, D d) {
                 d.name = r.requiredText("name");
                 if (!isSafeName(d.name)) r.fail("name", "may hold only letters, digits and _ . + -");
               },
               true});
  k.push_back({"source", "text", "\"\"", "a catalogue entry", "",
               "where the data comes from (datasets/catalog.yaml, `bench data list`): its loader is the type, its cache folder the path; "
               "fetched by `bench run --fetch`",
               [](R r, D d) {
                 d.source = r.text("source", "");
                 if (d.source.empty()) return;
                 if (r.has("path")) r.fail("path", "give source (a catalogue entry) or path, not both");
                 const CatalogEntry* e = nullptr;
                 try {
                   e = &defaultCatalog().at(d.source);
                 } catch (const Error& x) {
                   r.fail("source", x.what());
                 }
                 d.type = e->loader;
                 d.path = datasetPath(DataStore::fromEnvironment(), *e);
               }});
  k.push_back({"type", "choice", "(required without source)", knownDatasetTypes(), "", "the dataset's layout: which loader reads it",
               [](R r, D d) {
                 if (!d.source.empty()) {
                   const std::string t = r.text("type", d.type);
                   if (t != d.type) r.fail("type", "'" + t + "' but the catalogue's " + d.source + " is read by the " + d.type + " loader");
                   return;
                 }
                 d.type = r.requiredText("type");
                 if (!isKnownDatasetType(d.type)) r.fail("type", "unknown dataset type '" + d.type + "' (" + knownDatasetTypes() + ")");
               },
               true});
  k.push_back({"path", "text", "(required but for castle, synthetic)", "an existing folder", "",
               "the dataset's root, in its public layout (castle: visp-images-data's Castle-simu; synthetic: where it is generated, "
               "by default under the output folder)",
               [](R r, D d) {
                 if (!d.source.empty()) return;  // the catalogue's folder (path with source: refused above)
                 d.path = r.text("path", "");
                 if (d.type == "castle" && d.path.empty()) d.path = defaultCastlePath();
                 if (d.path.empty() && d.type != "synthetic")
                   r.fail("path", "is required for a dataset of type " + d.type + " (or name a catalogue entry with source:)");
                 if (d.type != "synthetic" && !fs::exists(d.path)) r.fail("path", "'" + d.path + "' does not exist");
               },
               true});
  k.push_back({"frames", "[first, last]", "[0, -1]", "first >= 0; last -1: to the end", "",
               "the frames used, by position in the dataset's own order, last included", [](R r, D d) {
                 const std::vector<long long> f = r.integers("frames", -1, kMaxFrames);
                 if (f.size() != 2) r.fail("frames", "must be [first, last] (last -1 for the end)");
                 if (f[0] < 0) r.fail("frames", "the first frame must be 0 or later");
                 d.first = static_cast<long>(f[0]);
                 d.last = static_cast<long>(f[1]);
               }});
  k.push_back({"stride", "integer", "1", ">= 1", "", "every stride-th frame of the range",
               [](R r, D d) { d.stride = static_cast<long>(r.integer("stride", 1, 1, kMaxFrames)); }});
  k.push_back({"resize", "number", "1", "> 0 .. 4", "", "images (and depth, intrinsics) scaled by this factor on load", [](R r, D d) {
                 d.resize = r.number("resize", 1.0);
                 if (!(d.resize > 0 && d.resize <= 4))
                   r.fail("resize", "must be " + optionRangePhrase(0, 4, true) + ", not " + optionNumberText(d.resize));
               }});
  k.push_back({"intrinsics", "[fx, fy, cx, cy]", "the dataset's", "four numbers > 0", "px", "overrides the dataset's own intrinsics", [](R r, D d) {
                 const std::vector<double> v = r.numbers("intrinsics");
                 if (v.size() != 4) r.fail("intrinsics", "must be [fx, fy, cx, cy]");
                 for (double x : v)
                   if (!(x > 0)) r.fail("intrinsics", "must be four positive numbers fx fy cx cy");
                 d.intrinsics = std::array<double, 4>{v[0], v[1], v[2], v[3]};
               }});
  k.push_back({"max_diff", "number", "0.02", "> 0", "s", "TUM layouts: largest stamp difference when colour, depth and ground truth are associated",
               [](R r, D d) {
                 d.max_diff = r.number("max_diff", 0.02);
                 if (!(d.max_diff > 0)) r.fail("max_diff", "must be above 0, not " + optionNumberText(d.max_diff));
               }});
  k.push_back({"georef", "{lat, lon, height, yaw}", "(none)", "lat, lon required (deg); height m; yaw deg", "",
               "geodetic origin and heading of the dataset's local frame: trajectories and clouds are also written georeferenced", [](R r, D d) {
                 const YamlReader g = r.child("georef");
                 g.allowKeys({"lat", "lon", "height", "yaw"});
                 for (const char* key : {"lat", "lon"})
                   if (!g.has(key)) g.fail(key, "is required (degrees)");
                 GeoOrigin o{g.number("lat", 0), g.number("lon", 0), g.number("height", 0), g.number("yaw", 0)};
                 try {
                   o.validate();
                 } catch (const std::invalid_argument& e) {
                   g.fail("", e.what());
                 }
                 d.georef = std::array<double, 4>{o.lat, o.lon, o.height, o.yaw_deg};
               }});
  k.push_back({"model_transform", "[tx, ty, tz, qx, qy, qz, qw]", "identity", "a unit quaternion", "m",
               "the model's (reference_mesh, model) frame to the dataset's world frame, as a TUM pose", [](R r, D d) {
                 const std::vector<double> t = r.numbers("model_transform");
                 if (t.size() != 7) r.fail("model_transform", "must be [tx, ty, tz, qx, qy, qz, qw]");
                 const std::string q = quaternionProblem(t[3], t[4], t[5], t[6]);
                 if (!q.empty()) r.fail("model_transform", q);
                 d.model_transform = std::array<double, 7>{t[0], t[1], t[2], t[3], t[4], t[5], t[6]};
               }});
  for (const char* key : {"reference_mesh", "model"}) {
    const std::string what = key == std::string("model")
                                 ? "the 3D model for the tracker (.cao, .wrl), instead of the dataset's"
                                 : "the mesh the cloud is measured against (C2M; .ply, .obj, .cao, .wrl), instead of the dataset's";
    k.push_back({key, "text", "\"\"", "an existing file", "", what, [key](R r, D d) {
                   const std::string p = r.text(key, "");
                   if (!p.empty() && !fs::exists(p)) r.fail(key, "'" + p + "' does not exist");
                   (key == std::string("model") ? d.model : d.reference_mesh) = p;
                 }});
  }
  k.push_back(
      {"synthetic", "mapping", "the scene's defaults", "`bench params synthetic`", "", "type synthetic: the generated scene's options", [](R r, D d) {
         if (d.type != "synthetic") r.fail("synthetic", "only a dataset of type synthetic takes these options");
         const YamlReader s = r.child("synthetic");
         if (!s.isMap()) r.fail("synthetic", "must be a mapping of option: value");
         Params p(s.toJson(), s.path(), s.keyLines());
         d.synthetic = SyntheticOptions::read(p);
         p.finish();
       }});
  k.push_back(
      {"perturb", "mapping", "(none)", perturbAxisNames(), "", "perturbation: axis: [levels]; one dataset per level (docs/experiments.md)", nullptr});
  k.push_back(
      {"perturb_mode", "choice", "each", "each | grid", "", "each: one axis at a time (the robustness curves); grid: every combination", nullptr});
  return k;
}

}  // namespace

const std::vector<DatasetKey>& datasetKeys() {
  static const std::vector<DatasetKey> k = makeKeys();
  return k;
}

DatasetSpec readDatasetEntry(const YamlReader& r) {
  std::vector<std::string> keys;
  for (const DatasetKey& k : datasetKeys()) keys.push_back(k.key);
  r.allowKeys(keys);
  DatasetSpec d;
  for (const DatasetKey& k : datasetKeys())
    if (k.read && (k.always || r.has(k.key))) k.read(r, d);
  return d;
}

std::vector<OptionInfo> describeDatasetOptions() {
  std::vector<OptionInfo> out;
  for (const DatasetKey& k : datasetKeys()) out.push_back({k.key, k.type, k.default_value, k.range, k.unit, k.doc});
  return out;
}

}  // namespace bench
