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

#include "src/report/metric_defs.h"
#include "src/report/statistics.h"

namespace bench {

enum class CellState { Value, Failed, NotMeasured, NotRun };

struct ReportCell {
  CellState state = CellState::NotRun;
  double mean = 0, std = 0;
  int n = 0;
  Interval ci;
  bool best = false;      // best of its row (among cells that did not diverge)
  bool diverged = false;  // some repeat was flagged (docs/metrics.md); the numbers are kept
  int ok = 0, runs = 0;   // successful and planned repeats
  std::string reason;     // why it failed, or which rule flagged it as diverged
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
  std::string reason;   // which side failed and why
};
struct RelativeTable {
  std::string pipeline, reference;
  std::vector<std::string> datasets;
  std::vector<std::vector<RelativeCell>> cells;  // [dataset][k] for relativeKeys()
  std::vector<std::optional<double>> means;      // [k]
  std::size_t wilcoxon_pairs = 0;
  std::optional<WilcoxonResult> wilcoxon;
};

// A cell with failed, diverged or warned-of repeats: the reasons, per repeat ("#K: reason; ...").
struct CellNote {
  std::string dataset, pipeline, failed, diverged, warnings;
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
  std::vector<std::string> problems;
};

// The metric keys of the relative table's columns: time, last pose, pairwise.
const std::vector<std::string>& relativeKeys();

// `reference`: the pipeline of the relative tables (empty: the first); `keys`: the metric tables,
// in order. Throws Error on an unknown reference.
// `break_fraction`: the registered fraction below which a pipeline counts as broken (robustness).
constexpr double kDefaultBreakFraction = 0.8;
ReportModel buildReport(const nlohmann::json& summary, const std::string& reference, std::uint64_t seed,
                        const std::vector<std::string>& keys = paperTableKeys(), double break_fraction = kDefaultBreakFraction);

}  // namespace bench
