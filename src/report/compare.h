#pragma once
// The regression gate: two summaries (a committed baseline and a new run) compared cell by cell
// (dataset x pipeline). A cell regresses when an accuracy metric worsens by more than the
// accuracy tolerance, the wall time grows by more than the time tolerance, or a run that used to
// succeed now fails.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bench {

struct CompareOptions {
  double tol_accuracy = 0.10;  // relative (0.10 = 10 %)
  double tol_time = 0.25;
  double abs_accuracy = 1e-4;  // differences below this (metres / degrees / fraction) never count
  double abs_time = 1.0;       // seconds
};

struct CompareRow {
  std::string dataset, pipeline, metric;
  double baseline = 0, current = 0;
  bool regressed = false;
  std::string note;  // "new cell", "now failing", "fixed", ...
};

struct CompareResult {
  std::vector<CompareRow> rows;
  int regressions = 0;
};

CompareResult compareSummaries(const nlohmann::json& baseline, const nlohmann::json& current, const CompareOptions& o);
std::string compareMarkdown(const CompareResult& r, const CompareOptions& o);
// A summary.json, or a results folder holding one.
nlohmann::json loadSummary(const std::string& path);

}  // namespace bench
