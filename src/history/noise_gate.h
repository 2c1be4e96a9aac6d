#pragma once
// The regression gate's noise, from the results database: for each cell of a new results folder
// and each figure the gate checks, the noise of the cell's last sessions before the new one that
// share its identity (dataset, data, pipeline and evaluation: only the harness revision may
// differ), and whether the cell is unstable (bimodal over them, repeats that disagree, or a mix of
// diverged and not; for its status, failing in some of them and not in others). `bench compare
// --db` passes it to compareSummaries.
#include <nlohmann/json.hpp>
#include <string>

#include "src/db/results_db.h"
#include "src/history/history_model.h"
#include "src/core/noise_model.h"

namespace bench {

NoiseTable noiseFromDatabase(const ResultsDb& db, const std::string& new_folder, const nlohmann::json& new_summary, const HistoryOptions& o);

}  // namespace bench
