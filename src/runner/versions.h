#pragma once
// Versions of the harness and of the libraries and tools it uses, and the machine it ran on.
#include <nlohmann/json.hpp>

namespace bench {

nlohmann::json harnessVersions();  // harness, git revision, OpenCV, Eigen, compiler
nlohmann::json machineInfo();      // CPU model, cores, memory
nlohmann::json packageVersions();  // Debian package versions of the libraries and tools

}  // namespace bench
