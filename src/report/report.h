#pragma once
// `bench report`: the comparison paper's tables from a results folder — one table per metric
// (datasets as rows, pipelines as columns, mean ± std over repeats and, in Markdown and JSON, a
// bootstrap 95 % CI [lo, hi] when
// there are several, the best value per row marked, failed cells marked), the relative table
// against a reference pipeline (its Table X), and paired Wilcoxon tests between pipelines.
#include <nlohmann/json.hpp>
#include <string>

#include "src/report/report_model.h"

namespace bench {

enum class ReportFormat { Markdown, Csv, Latex, Json, Html };
ReportFormat parseReportFormat(const std::string& s);  // md | csv | latex | json | html

struct ReportOptions {
  ReportFormat format = ReportFormat::Markdown;
  ModelOptions model;  // reference, bootstrap seed, break fraction, registered margin (report_model.h)
};

// Every format but HTML (which needs the run folders: html_report.h).
std::string renderReport(const nlohmann::json& summary, const ReportOptions& o);

}  // namespace bench
