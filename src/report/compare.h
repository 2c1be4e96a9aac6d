#pragma once
// The regression gate: two summaries (a committed baseline and a new run) compared cell by cell
// (dataset x pipeline). A cell regresses when an accuracy metric worsens by more than the
// accuracy tolerance, the wall time grows by more than the time tolerance, the registered share
// falls by more than its tolerance, a repeat that used to succeed now fails, or a run becomes
// partial (too little to align).
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/noise_model.h"

namespace bench {

struct CompareOptions {
  double tol_accuracy = 0.10;  // relative (0.10 = 10 %)
  double tol_time = 0.25;
  // The registered share may fall by at most this much (absolute: 0.01 = 1 % of the frames): one
  // view of 16 lost, or 7 frames of 600, is a regression.
  double tol_registered = 0.01;
  double abs_accuracy = 1e-4;         // differences below this (metres / degrees / fraction) never count
  double abs_time = 1.0;              // seconds
  const NoiseTable* noise = nullptr;  // none: the floor tolerances alone decide
};

struct CompareRow {
  std::string dataset, pipeline, metric;
  double baseline = 0, current = 0;
  bool regressed = false;
  std::string note;       // "new cell", "now failing", "fixed", ...
  bool measured = true;   // the new summary has the figure (false: "no longer measured")
  bool unstable = false;  // the cell is unstable: neither a pass nor a regression (note says why)
};

struct CompareResult {
  std::vector<CompareRow> rows;
  int regressions = 0;
  int unstable = 0;
};

CompareResult compareSummaries(const nlohmann::json& baseline, const nlohmann::json& current, const CompareOptions& o);
std::string compareMarkdown(const CompareResult& r, const CompareOptions& o);
// A summary.json, or a results folder holding one.
nlohmann::json loadSummary(const std::string& path);

}  // namespace bench
