#pragma once
// One small writer per format of the report model (report_model.h). Each only lays out what the
// model says: values, spreads, CIs, the best of a row, failures and divergence.
#include <string>

#include "src/report/report_model.h"

namespace bench {

std::string reportMarkdown(const ReportModel& m);
// tables.md: every metric table, the cells as the summary shows them (no CI, no best mark).
std::string metricTablesMarkdown(const ReportModel& m);
std::string reportCsv(const ReportModel& m);
std::string reportLatex(const ReportModel& m);  // tables for \input; needs \usepackage{booktabs}
std::string reportJson(const ReportModel& m);

// The text of a value cell: "mean" or "mean ± std" (`pm` between them) with the metric's decimals.
std::string valueText(const ReportCell& c, const MetricDef& m, const std::string& pm);
// The Wilcoxon line of a relative table ("" when there were no pairs).
std::string wilcoxonLine(const RelativeTable& t);
// Where pipeline k breaks on a robustness curve: "blur=3 (registered 0.42 < 0.8)", or
// "none up to blur=5".
std::string breakText(const RobustnessCurve& c, std::size_t k);
// A level as written in dataset names: %g.
std::string levelText(double level);

}  // namespace bench
