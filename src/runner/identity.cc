#include "src/runner/identity.h"

#include <cstdio>
#include <sstream>

#include "build_revision.h"
#include "datasets/loaders/registry.h"
#include "src/io/trajectory_io.h"

namespace bench {

nlohmann::json runIdentity(const CellSpec& spec) {
  const nlohmann::json pipeline = {
      {"type", spec.pipeline.type}, {"params", spec.pipeline.params}, {"threads", spec.threads}, {"timeout", spec.timeout}};
  nlohmann::json id = {{"dataset", hashText(spec.dataset.identityJson().dump())},
                       {"data", spec.data_fingerprint},
                       {"pipeline", hashText(pipeline.dump())},
                       {"evaluation", hashText(evalOptionsToJson(spec.eval).dump())},
                       {"seed", spec.seed},
                       {"revision", BENCH_GIT_REVISION}};
  id["hash"] = hashText(id.dump());
  return id;
}

std::string identityChange(const nlohmann::json& before, const nlohmann::json& now) {
  if (!before.is_object() || !before.contains("hash")) return "identity (not recorded)";
  if (before.value("hash", "") == now.value("hash", "")) return "";
  std::string out;
  for (const char* k : {"dataset", "data", "pipeline", "evaluation", "seed", "revision"})
    if (!before.contains(k) || before[k] != now[k]) out += (out.empty() ? "" : ", ") + std::string(k);
  return out.empty() ? "identity" : out;
}

std::string datasetFingerprint(const DatasetSpec& spec) {
  try {
    return datasetFingerprint(loadDataset(spec));
  } catch (const std::exception& e) {
    return unloadableFingerprint(e.what());
  }
}

std::string unloadableFingerprint(const std::string& reason) { return "unloadable: " + reason; }

std::string datasetFingerprint(const Dataset& d) {
  std::ostringstream s;
  s.precision(17);
  s << d.K.fx << " " << d.K.fy << " " << d.K.cx << " " << d.K.cy << " " << d.K.width << " " << d.K.height << "\n";
  for (double k : d.distortion) s << k << " ";  // nothing when there is none: fingerprints stay as they were
  if (!d.distortion.empty()) s << "\n";
  if (d.flip_vertical) s << "flipped\n";
  for (const Frame& f : d.frames) s << f.stamp << " " << f.image << " " << f.depth << "\n";
  s << formatTum(d.groundTruth()) << d.reference_mesh << "\n" << d.model << "\n";
  return hashText(s.str());
}

}  // namespace bench
