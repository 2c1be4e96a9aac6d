#include "datasets/dataset_spec.h"

#include <algorithm>
#include <iterator>

#include "datasets/dataset_types.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
// Every dataset type, once (their loaders: datasets/loaders/registry.cc).
const char* const kTypes[] = {"tum", "strecha", "7scenes", "eth3d", "euroc", "kitti", "icl-nuim", "castle", "visp-mbt", "synthetic"};
}  // namespace

bool isKnownDatasetType(const std::string& t) { return std::find(std::begin(kTypes), std::end(kTypes), t) != std::end(kTypes); }
std::string knownDatasetTypes() { return joinNames(kTypes); }

std::string defaultCastlePath() { return "/usr/share/visp-images-data/ViSP-images/mbt-depth/Castle-simu"; }

void DatasetSpec::validate() const {
  const std::string where = "dataset '" + name + "': ";
  if (name.empty()) throw Error("dataset: 'name' is required");
  if (!isKnownDatasetType(type)) throw Error(where + "unknown type '" + type + "' (" + knownDatasetTypes() + ")");
  if (path.empty() && type != "castle" && type != "synthetic") throw Error(where + "'path' is required");
  if (first < 0) throw Error(where + "'frames' must start at 0 or later");
  if (last >= 0 && last < first) throw Error(where + "'frames' range is empty (last < first)");
  if (stride < 1) throw Error(where + "'stride' must be at least 1");
  if (!(resize > 0 && resize <= 4)) throw Error(where + "'resize' must be in (0, 4]");
  if (intrinsics)
    for (double v : *intrinsics)
      if (!(v > 0)) throw Error(where + "'intrinsics' must be four positive numbers fx fy cx cy");
  if (!(max_diff > 0)) throw Error(where + "'max_diff' must be positive");
  if (type == "synthetic") synthetic.validate(where);
  for (const PerturbAxis& a : perturbAxes()) {
    const std::string why = Perturbation().set(a.name, perturb.*a.field);
    if (!why.empty()) throw Error(where + "perturb." + a.name + ": " + why);
  }
  if (!(resize * perturb.resolution <= 4)) throw Error(where + "'resize' times the perturbation's resolution must be at most 4");
}

nlohmann::json DatasetSpec::toJson() const {
  nlohmann::json j = {{"name", name},     {"type", type},         {"path", path},
                      {"first", first},   {"last", last},         {"stride", stride},
                      {"resize", resize}, {"max_diff", max_diff}, {"reference_mesh", reference_mesh},
                      {"model", model}};
  if (!source.empty()) j["source"] = source;
  if (intrinsics) j["intrinsics"] = *intrinsics;
  if (model_transform) j["model_transform"] = *model_transform;
  if (georef) j["georef"] = *georef;
  if (type == "synthetic") j["synthetic"] = synthetic.toJson();
  if (perturb.any()) j["perturb"] = perturb.toJson();  // only then: other identities stay
  if (!perturb_base.empty()) j["perturbation"] = {{"base", perturb_base}, {"levels", perturb_levels}};
  return j;
}

nlohmann::json DatasetSpec::identityJson() const {
  nlohmann::json j = toJson();
  j.erase("perturbation");
  return j;
}

DatasetSpec DatasetSpec::fromJson(const nlohmann::json& j) {
  DatasetSpec s;
  s.name = j.at("name");
  s.type = j.at("type");
  s.path = j.at("path");
  s.first = j.at("first");
  s.last = j.at("last");
  s.stride = j.at("stride");
  s.resize = j.at("resize");
  s.max_diff = j.at("max_diff");
  s.source = j.value("source", "");
  s.reference_mesh = j.value("reference_mesh", "");
  s.model = j.value("model", "");
  if (j.contains("intrinsics")) s.intrinsics = j["intrinsics"].get<std::array<double, 4>>();
  if (j.contains("model_transform")) s.model_transform = j["model_transform"].get<std::array<double, 7>>();
  if (j.contains("georef")) s.georef = j["georef"].get<std::array<double, 4>>();
  if (j.contains("synthetic")) s.synthetic = SyntheticOptions::fromJson(j["synthetic"]);
  if (j.contains("perturb")) s.perturb = Perturbation::fromJson(j["perturb"]);
  if (j.contains("perturbation")) {
    s.perturb_base = j["perturbation"].at("base");
    s.perturb_levels = j["perturbation"].at("levels");
  }
  return s;
}

}  // namespace bench
