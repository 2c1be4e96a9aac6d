#pragma once
// The table `bench run` prints when it ends: one line per (dataset, pipeline) with ATE,
// registered fraction, wall time and status, failed and diverged cells marked. Plain text, fixed
// columns; pure.
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

std::string terminalSummary(const nlohmann::json& summary);

}  // namespace bench
