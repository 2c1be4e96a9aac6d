#pragma once
// The HTML report: one self-contained page (inline CSS and JavaScript, plots drawn as inline SVG,
// nothing fetched) with the overview, the paper tables (best per row, 95 % CIs, failed and
// diverged cells with their reason on hover, sortable columns), the relative tables, every run's
// detail (figures, stage times, log tail, links to its files, trajectory top view against the
// ground truth, error over time, C2M histogram) and the manifest (revision, config, machine).
#include <nlohmann/json.hpp>
#include <string>

#include "src/html/page_assets.h"
#include "src/report/report_model.h"

namespace bench {

struct HtmlPage {
  std::string title;
  nlohmann::json manifest = nlohmann::json::object();
  nlohmann::json runs = nlohmann::json::array();  // collectRunDetails()
  std::string link_prefix;                        // how links to run files start ("" next to runs/)
};

std::string reportHtml(const ReportModel& m, const nlohmann::json& summary, const HtmlPage& page);

// The page of a results folder: its summary, manifest and run folders. `link_prefix` as above.
std::string htmlReportOf(const std::string& run_dir, const nlohmann::json& summary, const std::string& link_prefix, const ModelOptions& o = {});
// Writes RUN_DIR/index.html (atomically) from its summary.
void writeHtmlReport(const std::string& run_dir, const nlohmann::json& summary);

}  // namespace bench
