#pragma once
// Summary tables of a results folder: one row per (dataset, pipeline) with registered frames,
// last-pose error, pairwise error, ATE, RPE, wall time and peak memory (mean over repeats, with
// the spread when there are several); and the paper-style tables (datasets as rows, pipelines as
// columns, one table per metric). Failed cells are marked, never shown as zero error.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/results/metric_defs.h"

namespace bench {

// Reads every RUN_DIR/runs/*/*/rep-*/metrics.json; returns the aggregated summary.
nlohmann::json collectSummary(const std::string& run_dir);
// Writes summary.json, summary.csv, summary.md, tables.md and index.html (the HTML report) into
// run_dir; returns the summary.
nlohmann::json writeSummary(const std::string& run_dir);

// The row of (dataset, pipeline) in a summary, or null.
const nlohmann::json* summaryRow(const nlohmann::json& summary, const std::string& dataset, const std::string& pipeline);

// The status of a row, as every table shows it: "ok", "FAILED" (no repeat succeeded), or the
// counts of failed, partial and diverged repeats ("1 FAILED", "2 PARTIAL", "1 FAILED, 1 DIVERGED").
std::string cellStatus(const nlohmann::json& row);

// What a cell reconstructed, shown next to each of its errors (docs/metrics.md, "Completeness in
// every comparison"): its successful and planned repeats and the frames they registered.
struct CellCompleteness {
  int ok = 0, runs = 0;
  long expected = 0;                            // frames asked for (0: not recorded)
  long registered_min = 0, registered_max = 0;  // over the successful repeats
  double share = -1;                            // mean registered fraction of the successful repeats (< 0: unknown)
  bool hasShare() const { return share >= 0; }
};
CellCompleteness completenessOf(const nlohmann::json& row);
// "13/16" (or "12-13/16" when the repeats differ, "registered 0.812" when the frame counts were
// not recorded), then "; 1 of 3 repeats" when some failed; "" when nothing succeeded.
std::string completenessText(const CellCompleteness& c);

std::string summaryMarkdown(const nlohmann::json& summary);
std::string summaryCsv(const nlohmann::json& summary);
std::string paperTablesMarkdown(const nlohmann::json& summary);

}  // namespace bench
