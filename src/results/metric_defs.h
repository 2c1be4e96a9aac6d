#pragma once
// The one table of the figures the summaries, reports and the regression gate show: key, title,
// unit, where the figure is in a run's metrics.json, decimals, which direction is better and
// whether the gate checks it. Every table writer and the gate read it; a new figure is one line.
#include <string>
#include <vector>

namespace bench {

// Which tolerance of `bench compare` applies: relative for accuracy and time, absolute (a share
// of the frames) for completeness.
enum class Gate { None, Accuracy, Time, Completeness };

struct MetricDef {
  std::string key, title, unit, pointer;  // pointer: JSON pointer into metrics.json
  int precision;
  bool higher_is_better = false;
  Gate gate = Gate::None;
  // "Title (unit)", or the title alone for a dimensionless figure.
  std::string heading() const { return unit.empty() ? title : title + " (" + unit + ")"; }
};

const std::vector<MetricDef>& summaryMetrics();
// "accuracy", "time", "completeness" or "" (none): the gate's name in the results database and
// the Python module.
const char* gateName(Gate g);
// The metric with this key, or null.
const MetricDef* findMetric(const std::string& key);
// The keys of the comparison paper's tables, in its order, then the harness's own blocks.
const std::vector<std::string>& paperTableKeys();

}  // namespace bench
