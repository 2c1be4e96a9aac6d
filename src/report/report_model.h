#pragma once
// The report as data: what `bench report` shows, built once from a summary (pure, no I/O), and
// written by one small writer per format (report_writers.h). Each metric table has datasets as
// rows and pipelines as columns; a cell is a value (mean, spread, bootstrap CI, best of its row,
// diverged or not), a failure with its reason, a figure the run did not measure, or a cell the
// matrix did not have.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "src/results/metric_defs.h"
#include "src/report/statistics.h"
#include "src/report/summary.h"

namespace bench {

enum class CellState { Value, Failed, NotMeasured, NotRun };

struct ReportCell {
  CellState state = CellState::NotRun;
  double mean = 0, std = 0;
  int n = 0;  // the successful repeats the statistics are over
  Interval ci;
  bool best = false;              // best of its row, among the ranked cells
  bool diverged = false;          // some repeat was flagged (docs/metrics.md); the numbers are kept
  bool partial = false;           // some repeat had too little to align (docs/metrics.md, "Partial runs"); numbers kept
  int ok = 0, runs = 0;           // successful and planned repeats
  CellCompleteness completeness;  // what it reconstructed: shown next to every error
  // May be the best of its row: every repeat succeeded, none diverged or partial, and it
  // registered within the margin of the row's best share; else `unranked` says why.
  bool ranked = false;
  std::string unranked;
  std::string reason;  // why it failed, or which rule flagged it as diverged or partial
};

struct ReportTable {
  const MetricDef* metric = nullptr;
  std::vector<std::string> datasets;           // rows
  std::vector<std::vector<ReportCell>> cells;  // [dataset][pipeline]
};

// The paper's Table X: (pipeline - reference) / reference per dataset, with a mean row, and a
// paired Wilcoxon test on ATE over the datasets where both succeeded.
struct RelativeCell {
  std::optional<double> value;
  bool failed = false;  // no value because a side failed (else: not measured)
  // Both sides succeeded in every repeat, neither diverged or was partial, and they registered
  // within the margin of each other's share: else the value is kept but left out of the mean and
  // the Wilcoxon test, and `reason` says why.
  bool comparable = true;
  std::string reason;  // which side failed and why, or why the two are not comparable
};
struct RelativeTable {
  std::string pipeline, reference;
  std::vector<std::string> datasets;
  std::vector<std::vector<RelativeCell>> cells;  // [dataset][k] for relativeKeys()
  std::vector<std::optional<double>> means;      // [k]
  std::size_t wilcoxon_pairs = 0;                // datasets where the two are comparable (RelativeCell::comparable)
  std::vector<std::string> wilcoxon_left_out;    // "dataset: why" for the datasets left out of the test
  std::optional<WilcoxonResult> wilcoxon;
};

// A cell with failed, diverged or warned-of repeats: the reasons, per repeat ("#K: reason; ...").
struct CellNote {
  std::string dataset, pipeline, failed, diverged, partial, warnings;
};

// A parameter sweep (src/config/sweep.h): one entry's combinations side by side per dataset on
// ATE RMSE, the best of each dataset marked (among the combinations that did not diverge and
// registered at least `break_fraction` of the frames).
struct SweepView {
  std::string base;
  std::vector<std::string> params;     // the swept parameters, in name order
  std::vector<std::string> pipelines;  // [combination] its pipeline name
  std::vector<nlohmann::json> values;  // [combination] parameter -> value
  std::vector<std::string> datasets;
  std::vector<std::vector<ReportCell>> cells;  // [dataset][combination]
  std::vector<std::vector<char>> sound;        // [dataset][combination] may be the best (see above)
  std::vector<int> best;                       // [dataset] the best combination, -1: none succeeded
};

// A perturbed dataset's family (the config's perturb:): per axis, each pipeline's ATE RMSE and
// registered fraction against the level (the other axes at their identity), and where each
// pipeline breaks: the first level, in order of severity, at which a repeat fails or diverges
// or the registered fraction falls below `break_fraction`.
struct RobustnessCurve {
  std::string axis;
  std::vector<double> levels;                            // by severity, the identity first
  std::vector<std::string> datasets;                     // [level] the dataset row
  std::vector<std::vector<ReportCell>> ate, registered;  // [level][pipeline]
  std::vector<int> breaks;                               // [pipeline] the level it breaks at, -1: none
  std::vector<std::string> why;                          // [pipeline] what broke it there
};
struct RobustnessView {
  std::string base;
  std::vector<std::string> pipelines;
  std::vector<RobustnessCurve> curves;  // one per axis, in name order
};

struct ReportModel {
  std::string run_dir;
  std::vector<std::string> datasets, pipelines;
  std::vector<ReportTable> tables;         // paperTableKeys() order; a table without any figure is left out
  std::vector<RelativeTable> relative;     // one per pipeline other than the reference
  std::vector<CellNote> notes;             // in the summary's row order
  std::vector<SweepView> sweeps;           // in the order of their first combination
  std::vector<RobustnessView> robustness;  // in the order of their first dataset
  double break_fraction = 0;
  double registered_margin = 0;
  std::vector<std::string> problems;
};

// The metric keys of the relative table's columns: time, last pose, pairwise.
const std::vector<std::string>& relativeKeys();

// The registered fraction below which a pipeline counts as broken (robustness).
constexpr double kDefaultBreakFraction = 0.8;
// How far below the best registered share of its row (a dataset) a cell may be and still be
// ranked (bold, sweeps' best, relative tables' means, Wilcoxon pairs): 0.05, one view in twenty.
constexpr double kDefaultRegisteredMargin = 0.05;

struct ModelOptions {
  std::string reference;                             // the pipeline of the relative tables (empty: the first)
  std::uint64_t seed = 1;                            // bootstrap
  std::vector<std::string> keys = paperTableKeys();  // the metric tables, in order
  double break_fraction = kDefaultBreakFraction;
  double registered_margin = kDefaultRegisteredMargin;
};

// Throws Error on an unknown reference.
ReportModel buildReport(const nlohmann::json& summary, const ModelOptions& o = {});

}  // namespace bench
