#pragma once
// One small writer per format of the report model (report_model.h). Each only lays out what the
// model says: values, spreads, CIs, the best of a row, failures and divergence.
#include <string>
#include <vector>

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
// Text from outside (a program's error, a config's string) in a Markdown line or table cell:
// `|`, `\`, backticks and the HTML characters escaped, line breaks as spaces, so that nothing a
// pipeline prints can break a table or run in a viewer (the other writers: latex esc, html
// xmlEscape, csv field quoting).
std::string mdText(const std::string& s);
// What the cell reconstructed, as every table shows it beside the figure: "13/16",
// "13/16; 2 of 3 repeats" ("" when nothing succeeded). The same text in every format.
std::string completenessNote(const ReportCell& c);
// The marks of a value cell's repeats, in the words of the tables: " (PARTIAL)", " (DIVERGED)".
std::string repeatMarks(const ReportCell& c);
// The cells of a table that may not be its best, one line each: "dataset / pipeline: why".
std::vector<std::string> unrankedLines(const ReportModel& m, const ReportTable& t);
// The Wilcoxon line of a relative table ("" when there were no pairs).
std::string wilcoxonLine(const RelativeTable& t);
// Where pipeline k breaks on a robustness curve: "blur=3 (registered 0.42 < 0.8)", or
// "none up to blur=5".
std::string breakText(const RobustnessCurve& c, std::size_t k);
// A level as written in dataset names: %g.
std::string levelText(double level);

}  // namespace bench
