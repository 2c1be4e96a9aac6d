#pragma once
// The dataset types a config may name (their loaders: datasets/loaders/registry.h), and where a
// type's data lives when the config gives no path.
#include <string>

namespace bench {

bool isKnownDatasetType(const std::string& type);
std::string knownDatasetTypes();
// Default location of ViSP's Castle-simu data (Debian package visp-images-data).
std::string defaultCastlePath();

}  // namespace bench
