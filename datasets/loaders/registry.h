#pragma once
// Dataset types and their loaders.
#include <string>

#include "datasets/dataset.h"
#include "datasets/dataset_spec.h"
#include "datasets/dataset_types.h"

namespace bench {

// True when `type` has a loader (every type of knownDatasetTypes() must).
bool hasDatasetLoader(const std::string& type);
// Reads the dataset's frame list and ground truth (not the images). For `synthetic`, the
// dataset must have been generated first (prepareDataset, datasets/synthetic/generator.h).
Dataset loadDataset(const DatasetSpec& spec);

// The individual loaders, on an unselected frame list; loadDataset applies range, stride, resize.
Dataset loadTum(const DatasetSpec& spec);
Dataset loadStrecha(const DatasetSpec& spec);
Dataset loadSevenScenes(const DatasetSpec& spec);
Dataset loadEth3d(const DatasetSpec& spec);
Dataset loadEuroc(const DatasetSpec& spec);
Dataset loadKitti(const DatasetSpec& spec);
Dataset loadIclNuim(const DatasetSpec& spec);
Dataset loadCastle(const DatasetSpec& spec);
Dataset loadVispMbt(const DatasetSpec& spec);

}  // namespace bench
