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

using D = DatasetSpec;
using Table = OptionTable<D>;
using P = Params&;
using K = const std::string&;

// A row read by its own code: how `bench params dataset` shows it, and how it is read.
void row(Table& t, std::string key, Table::Shape shape, std::string unit, std::string doc, Table::CustomRead read) {
  t.custom(std::move(key), std::move(shape), std::move(read), nullptr, std::move(doc), std::move(unit));
}

Table makeTable() {
  Table t;
  row(t, "name", {"text", "(required)", "letters, digits, _ . + -"}, "", "the dataset's name in tables and run folders", [](P p, K k, D& d) {
    d.name = p.text(k, "");
    if (d.name.empty()) p.fail(k, "is required");
    if (!isSafeName(d.name)) p.fail(k, "may hold only letters, digits and _ . + -");
  });
  t.readWhenAbsent();
  row(t, "source", {"text", "\"\"", "a catalogue entry"}, "",
      "where the data comes from (datasets/catalog.yaml, `bench data list`): its loader is the type, its cache folder the path; "
      "fetched by `bench run --fetch`",
      [](P p, K k, D& d) {
        d.source = p.text(k, "");
        if (d.source.empty()) return;
        if (!p.value("path").is_null()) p.fail("path", "give source (a catalogue entry) or path, not both");
        const CatalogEntry* e = nullptr;
        try {
          e = &defaultCatalog().at(d.source);
        } catch (const Error& x) {
          p.fail(k, x.what());
        }
        d.type = e->loader;
        d.path = datasetPath(DataStore::fromEnvironment(), *e);
      });
  row(t, "type", {"choice", "(required without source)", knownDatasetTypes()}, "", "the dataset's layout: which loader reads it", [](P p, K k, D& d) {
    if (!d.source.empty()) {
      const std::string type = p.text(k, d.type);
      if (type != d.type) p.fail(k, "'" + type + "' but the catalogue's " + d.source + " is read by the " + d.type + " loader");
      return;
    }
    d.type = p.text(k, "");
    if (d.type.empty()) p.fail(k, "is required");
    if (!isKnownDatasetType(d.type)) p.fail(k, "unknown dataset type '" + d.type + "' (" + knownDatasetTypes() + ")");
  });
  t.readWhenAbsent();
  row(t, "path", {"text", "(required but for castle, synthetic)", "an existing folder"}, "",
      "the dataset's root, in its public layout (castle: visp-images-data's Castle-simu; synthetic: where it is generated, "
      "by default under the output folder)",
      [](P p, K k, D& d) {
        if (!d.source.empty()) return;  // the catalogue's folder (path with source: refused above)
        d.path = p.text(k, "");
        if (d.type == "castle" && d.path.empty()) d.path = defaultCastlePath();
        if (d.path.empty() && d.type != "synthetic")
          p.fail(k, "is required for a dataset of type " + d.type + " (or name a catalogue entry with source:)");
        if (d.type != "synthetic" && !fs::exists(d.path)) p.fail(k, "'" + d.path + "' does not exist");
      });
  t.readWhenAbsent();
  row(t, "frames", {"[first, last]", "[0, -1]", "first >= 0; last -1: to the end"}, "",
      "the frames used, by position in the dataset's own order, last included", [](P p, K k, D& d) {
        const std::vector<long long> f = p.integers(k, -1, kMaxFrames);
        if (f.size() != 2) p.fail(k, "must be [first, last] (last -1 for the end)");
        if (f[0] < 0) p.fail(k, "the first frame must be 0 or later");
        d.first = static_cast<long>(f[0]);
        d.last = static_cast<long>(f[1]);
      });
  row(t, "stride", {"integer", "1", ">= 1"}, "", "every stride-th frame of the range",
      [](P p, K k, D& d) { d.stride = p.integer(k, 1, 1, kMaxFrames); });
  row(t, "resize", {"number", "1", "> 0 .. 4"}, "", "images (and depth, intrinsics) scaled by this factor on load", [](P p, K k, D& d) {
    d.resize = p.number(k, 1.0);
    if (!(d.resize > 0 && d.resize <= 4)) p.fail(k, "must be " + optionRangePhrase(0, 4, true) + ", not " + optionNumberText(d.resize));
  });
  row(t, "intrinsics", {"[fx, fy, cx, cy]", "the dataset's", "four numbers > 0"}, "px", "overrides the dataset's own intrinsics", [](P p, K k, D& d) {
    const std::vector<double> v = p.numbers(k);
    if (v.size() != 4) p.fail(k, "must be [fx, fy, cx, cy]");
    for (double x : v)
      if (!(x > 0)) p.fail(k, "must be four positive numbers fx fy cx cy");
    d.intrinsics = std::array<double, 4>{v[0], v[1], v[2], v[3]};
  });
  row(t, "max_diff", {"number", "0.02", "> 0"}, "s", "TUM layouts: largest stamp difference when colour, depth and ground truth are associated",
      [](P p, K k, D& d) {
        d.max_diff = p.number(k, 0.02);
        if (!(d.max_diff > 0)) p.fail(k, "must be above 0, not " + optionNumberText(d.max_diff));
      });
  row(t, "georef", {"{lat, lon, height, yaw}", "(none)", "lat, lon required (deg); height m; yaw deg"}, "",
      "geodetic origin and heading of the dataset's local frame: trajectories and clouds are also written georeferenced", [](P p, K k, D& d) {
        Params g = p.child(k);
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
      });
  row(t, "model_transform", {"[tx, ty, tz, qx, qy, qz, qw]", "identity", "a unit quaternion"}, "m",
      "the model's (reference_mesh, model) frame to the dataset's world frame, as a TUM pose", [](P p, K k, D& d) {
        const std::vector<double> v = p.numbers(k);
        if (v.size() != 7) p.fail(k, "must be [tx, ty, tz, qx, qy, qz, qw]");
        const std::string q = quaternionProblem(v[3], v[4], v[5], v[6]);
        if (!q.empty()) p.fail(k, q);
        d.model_transform = std::array<double, 7>{v[0], v[1], v[2], v[3], v[4], v[5], v[6]};
      });
  for (const char* key : {"reference_mesh", "model"}) {
    const bool model = key == std::string("model");
    row(t, key, {"text", "\"\"", "an existing file"}, "",
        model ? "the 3D model for the tracker (.cao, .wrl), instead of the dataset's"
              : "the mesh the cloud is measured against (C2M; .ply, .obj, .cao, .wrl), instead of the dataset's",
        [model](P p, K k, D& d) {
          const std::string file = p.text(k, "");
          if (!file.empty() && !fs::exists(file)) p.fail(k, "'" + file + "' does not exist");
          (model ? d.model : d.reference_mesh) = file;
        });
  }
  row(t, "synthetic", {"mapping", "the scene's defaults", "`bench params synthetic`"}, "", "type synthetic: the generated scene's options",
      [](P p, K k, D& d) {
        if (d.type != "synthetic") p.fail(k, "only a dataset of type synthetic takes these options");
        if (!p.value(k).is_object()) p.fail(k, "must be a mapping of option: value");
        Params s = p.child(k);
        d.synthetic = SyntheticOptions::read(s);
        s.finish();
      });
  // Read by parseDatasets (config.cc), which expands one entry into several datasets.
  const auto expanded = [](P p, K k, D&) { (void)p.value(k); };
  row(t, "perturb", {"mapping", "(none)", perturbAxisNames()}, "", "perturbation: axis: [levels]; one dataset per level (docs/experiments.md)",
      expanded);
  row(t, "perturb_mode", {"choice", "each", "each | grid"}, "", "each: one axis at a time (the robustness curves); grid: every combination",
      expanded);
  return t;
}

}  // namespace

const OptionTable<DatasetSpec>& datasetTable() {
  static const Table t = makeTable();
  return t;
}

DatasetSpec readDatasetEntry(const YamlReader& r) {
  if (!r.isMap()) r.allowKeys({});  // not a mapping: named as such
  Params p = r.params(datasetTable().textKeys());
  p.allowKeys(datasetTable().blockKeys());
  return datasetTable().parsed(p);
}

std::vector<OptionInfo> describeDatasetOptions() { return datasetTable().describe(DatasetSpec()); }

}  // namespace bench
