#pragma once
// What the HTML report shows of each run, read from its folder: status, key figures, stage
// times, the tail of its log, its files, the aligned trajectory against the ground truth seen
// from above, the position error over time and the C2M histogram. Series are thinned to a few
// hundred points so that a page of hundreds of runs stays fast.
#include <nlohmann/json.hpp>
#include <string>

namespace bench {

// One JSON object per planned run of `manifest` (RUN_DIR/manifest.json, already read; without
// its "runs", every run folder), read from run_dir; a run
// without a folder or a readable metrics.json has only its status and reason.
nlohmann::json collectRunDetails(const std::string& run_dir, const nlohmann::json& manifest, std::size_t max_points = 200);

}  // namespace bench
