#pragma once
// A cell's figure over the sessions the results database holds: per session its repeats (how
// many succeeded, diverged, were partial), the figure's mean and range, whether it moved beyond
// the cell's noise since the sessions before it (a step), and what changed in the cell's identity
// there (pipeline params, data, evaluation, tool versions, revision). What `bench history` prints
// and history.html draws.
#include <optional>
#include <string>
#include <vector>

#include "src/core/noise_model.h"
#include "src/db/results_db.h"
#include "src/results/metric_defs.h"

namespace bench {

struct HistoryPoint {
  long long session = 0;
  std::string started_utc, revision, name, results_folder, machine;
  int repeats = 0, ok = 0, diverged = 0, partial = 0;
  std::vector<double> values;  // the figure of each successful repeat
  std::optional<double> mean;  // none when no repeat has the figure (all failed)
  double min = 0, max = 0;
  std::string failure;               // a failed repeat's reason
  std::vector<std::string> changes;  // what changed since the session before (empty for the first)
  bool step = false;                 // moved beyond the noise of the sessions before it
  double change = 0;                 // relative to the median of the sessions before (when step)
};

struct CellHistory {
  std::string dataset, pipeline;
  MetricDef metric;
  std::vector<HistoryPoint> points;  // oldest first
  NoiseModel noise;                  // of all the points with a figure
  bool unstable = false;
  std::string unstable_why;
};

struct HistoryOptions {
  std::string dataset, pipeline;  // empty: every cell
  std::string metric = "ate_rmse";
  double tol = 0.10;                         // the gate's accuracy floor: a smaller move is never a step
  double abs_floor = 1e-4;                   // nor one smaller than this (metres, degrees, shares)
  double time_tol = 0.25, time_floor = 1.0;  // for the wall time
  int window = 10;                           // sessions before a point its noise is measured on
};

// Every selected cell's history (cells in name order); an unknown metric key is an error naming
// the keys there are.
std::vector<CellHistory> cellHistories(const ResultsDb& db, const HistoryOptions& o);

// The gate's floor for a figure: a move smaller than this is never a step or a regression.
double floorFor(const MetricDef& m, double reference, const HistoryOptions& o);

// "unstable: ..." for a series of session means and the latest session's repeats ("" when
// stable): bimodal over its sessions, or repeats that disagree, or some repeats diverged and
// others not.
std::string instability(const NoiseModel& noise, const std::vector<double>& latest_repeats, int latest_diverged, int latest_ok, double floor);

}  // namespace bench
