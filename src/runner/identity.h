#pragma once
// What produced a run: a hash of its effective dataset spec, the data it found there (frame list
// and ground truth), its pipeline spec (type, params, threads, timeout), the evaluation options,
// its seed and the harness revision. metrics.json records it; `--resume` reruns a run whose
// identity changed, and the tables never average runs of another identity.
#include <nlohmann/json.hpp>
#include <string>

#include "datasets/dataset.h"
#include "src/runner/cell_spec.h"
#include "src/util/text.h"

namespace bench {

// {"dataset": h, "data": h, "pipeline": h, "evaluation": h, "seed": n, "revision": s, "hash": h}
nlohmann::json runIdentity(const CellSpec& spec);

// The components in which two identities differ, e.g. "pipeline, revision"; "" when equal.
// An identity missing from an older run differs in "identity (not recorded)".
std::string identityChange(const nlohmann::json& before, const nlohmann::json& now);

// A fingerprint of what a dataset spec loads: frame stamps and files, intrinsics, ground truth.
// A dataset that cannot be loaded gets "unloadable: <reason>" (its runs fail with that reason).
std::string datasetFingerprint(const DatasetSpec& spec);
// The same of a dataset already loaded from its spec, and of one whose loader refused it.
std::string datasetFingerprint(const Dataset& d);
std::string unloadableFingerprint(const std::string& reason);

}  // namespace bench
