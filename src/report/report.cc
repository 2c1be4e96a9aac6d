#include "src/report/report.h"

#include "src/report/report_model.h"
#include "src/report/report_writers.h"
#include "src/util/error.h"

namespace bench {

ReportFormat parseReportFormat(const std::string& s) {
  if (s == "md" || s == "markdown") return ReportFormat::Markdown;
  if (s == "csv") return ReportFormat::Csv;
  if (s == "latex" || s == "tex") return ReportFormat::Latex;
  if (s == "json") return ReportFormat::Json;
  if (s == "html") return ReportFormat::Html;
  throw Error("--format must be md, csv, latex, json or html, not '" + s + "'");
}

std::string renderReport(const nlohmann::json& summary, const ReportOptions& o) {
  if (!summary.contains("pipelines") || summary["pipelines"].empty()) throw Error("the results folder has no runs to report");
  const ReportModel m = buildReport(summary, o.model);
  switch (o.format) {
    case ReportFormat::Markdown:
      return reportMarkdown(m);
    case ReportFormat::Csv:
      return reportCsv(m);
    case ReportFormat::Latex:
      return reportLatex(m);
    case ReportFormat::Json:
      return reportJson(m);
    case ReportFormat::Html:
      break;
  }
  throw Error("the HTML report needs the results folder (bench report RESULTS_DIR --format html)");
}

}  // namespace bench
