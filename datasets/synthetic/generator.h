#pragma once
// `bench synth`: the embedded default dataset. Renders a scene from a known trajectory into
// TUM RGB-D layout (rgb/, depth/, rgb.txt, depth.txt, groundtruth.txt, intrinsics.txt), plus the
// scene mesh (mesh.ply) and the door-frame model (doors.cao, ViSP CAO format).
#include <string>

#include "datasets/dataset_spec.h"
#include "datasets/synthetic/synthetic_options.h"

namespace bench {

// Writes the dataset into `dir` (created). Deterministic for the options. Uses all cores. `dir`
// must be empty (or missing) or hold a synthetic dataset (synthetic.json), which is replaced;
// anything else is an error: a user's data is never overwritten.
void generateSynthetic(const std::string& dir, const SyntheticOptions& o);
// For a config's `type: synthetic`: generates into an empty (or missing) `dir`; reuses a dataset
// made with the same options; a folder with other options, or not made by bench, is an error.
void generateSyntheticIfNeeded(const std::string& dir, const SyntheticOptions& o);

// Generates a synthetic dataset when it is missing or was made with other options; no-op for
// the other types. Returns the path the dataset lives at.
std::string prepareDataset(const DatasetSpec& spec);

}  // namespace bench
