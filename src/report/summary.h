#pragma once
// Summary tables of a results folder: one row per (dataset, pipeline) with registered frames,
// last-pose error, pairwise error, ATE, RPE, wall time and peak memory (mean over repeats, with
// the spread when there are several); and the paper-style tables (datasets as rows, pipelines as
// columns, one table per metric). Failed cells are marked, never shown as zero error.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/report/metric_defs.h"

namespace bench {

// Reads every RUN_DIR/runs/*/*/rep-*/metrics.json; returns the aggregated summary.
nlohmann::json collectSummary(const std::string& run_dir);
// Writes summary.json, summary.csv, summary.md, tables.md and index.html (the HTML report) into
// run_dir; returns the summary.
nlohmann::json writeSummary(const std::string& run_dir);

// The row of (dataset, pipeline) in a summary, or null.
const nlohmann::json* summaryRow(const nlohmann::json& summary, const std::string& dataset, const std::string& pipeline);

// The status of a row, as every table shows it: "ok", "FAILED" (no repeat succeeded), or the
// counts of failed and diverged repeats ("1 FAILED", "2 DIVERGED", "1 FAILED, 1 DIVERGED").
std::string cellStatus(const nlohmann::json& row);

std::string summaryMarkdown(const nlohmann::json& summary);
std::string summaryCsv(const nlohmann::json& summary);
std::string paperTablesMarkdown(const nlohmann::json& summary);

}  // namespace bench
