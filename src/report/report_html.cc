#include "src/report/report_html.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/report/report_writers.h"
#include "src/html/svg_plot.h"
#include "src/report/run_details.h"
#include "src/report/summary.h"
#include "src/util/text.h"

namespace bench {
namespace {

std::string esc(const std::string& s) { return xmlEscape(s); }

// JSON for a <script type="application/json"> block: invalid UTF-8 replaced, and no '<' (so no
// "</script>" can end the block early).
std::string scriptJson(const nlohmann::json& j) {
  const std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  std::string r;
  r.reserve(s.size());
  for (char c : s) r += c == '<' ? std::string("\\u003c") : std::string(1, c);
  return r;
}

std::string number(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string stateClass(const ReportCell& c) {
  if (c.state == CellState::Failed) return "failed";
  if (c.state != CellState::Value) return "na";
  std::string cls = std::string(c.diverged ? "diverged" : c.partial ? "partial" : "") + (c.best ? " best" : "") + (c.ranked ? "" : " unranked");
  return trim(cls);
}

void paperCell(std::ostream& o, const ReportCell& c, const MetricDef& m) {
  o << "<td class=\"" << stateClass(c) << "\"";
  std::string title = c.reason;
  if (c.state == CellState::Value && !c.ranked) title = "not ranked: " + c.unranked + (title.empty() ? "" : "; " + title);
  if (!title.empty()) o << " title=\"" << esc(title) << "\"";
  if (c.state == CellState::Value) o << " data-v=\"" << number(c.mean) << "\"";
  o << ">";
  if (c.state == CellState::Failed)
    o << "FAILED";
  else if (c.state == CellState::NotMeasured)
    o << "n/a";
  else if (c.state == CellState::NotRun)
    o << "&ndash;<span class=\"sr\"> not run</span>";
  else {
    const std::string v = esc(valueText(c, m, " ± "));
    o << (c.best ? "<strong>" + v + "</strong>" : v);
    if (c.n > 1) o << " <small class=\"ci\">[" << fixed(c.ci.lo, m.precision) << ", " << fixed(c.ci.hi, m.precision) << "]</small>";
    const std::string note = completenessNote(c);
    if (!note.empty()) o << " <small class=\"frames\">(" << esc(note) << ")</small>";
    if (c.partial) o << " <span class=\"tag\">PARTIAL</span>";
    if (c.diverged) o << " <span class=\"tag\">DIVERGED</span>";
    if (!c.ranked) o << " <span class=\"unranked-mark\" aria-label=\"not ranked\">&Dagger;</span>";
  }
  o << "</td>";
}

const nlohmann::json* metricOf(const nlohmann::json& row, const char* key) {
  return row.contains("metrics") && row["metrics"].contains(key) ? &row["metrics"][key] : nullptr;
}

void overview(std::ostream& o, const nlohmann::json& s) {
  o << "<section id=\"overview\"><h2>Overview</h2>\n<table class=\"sortable\" id=\"overview-table\"><thead><tr><th>dataset</th><th>pipeline</th>"
       "<th>ok/runs</th><th>ATE rmse (m)</th><th>ATE, lost frames filled (m)</th><th>registered</th><th>wall time (s)</th><th>status</th></tr>"
       "</thead><tbody>\n";
  for (const auto& row : s["rows"]) {
    const int ok = row.value("ok", 0), runs = row.value("runs", 0);
    const std::string status = cellStatus(row);
    std::string why;
    for (const auto& f : row.value("failures", nlohmann::json::array())) why += (why.empty() ? "" : "; ") + f.value("error", std::string());
    for (const char* list : {"partial", "diverged"})
      for (const auto& d : row.value(list, nlohmann::json::array())) why += (why.empty() ? "" : "; ") + d.value("reason", std::string());
    o << "<tr><td>" << esc(row.value("dataset", "")) << "</td><td>" << esc(row.value("pipeline", "")) << "</td><td data-v=\"" << ok << "\">" << ok
      << "/" << runs << "</td>";
    for (const char* key : {"ate_rmse", "ate_complete", "registered", "wall_time"}) {
      const nlohmann::json* m = ok > 0 ? metricOf(row, key) : nullptr;
      if (!m) {
        if (ok == 0)
          o << "<td class=\"failed\" title=\"" << esc(why) << "\">FAILED</td>";
        else
          o << "<td class=\"na\">n/a</td>";
        continue;
      }
      const MetricDef* def = findMetric(key);
      const CellCompleteness c = completenessOf(row);
      const std::string frames =
          std::string(key) == "registered" && c.expected > 0 ? " <small class=\"frames\">(" + esc(completenessText(c)) + ")</small>" : "";
      o << "<td data-v=\"" << number((*m)["mean"].get<double>()) << "\">" << fixed((*m)["mean"].get<double>(), def->precision) << frames << "</td>";
    }
    const std::string cls = status == "ok"                                 ? ""
                            : status.find("FAILED") != std::string::npos   ? "failed"
                            : status.find("DIVERGED") != std::string::npos ? "diverged"
                                                                           : "partial";
    o << "<td class=\"" << cls << "\"" << (why.empty() ? "" : " title=\"" + esc(why) + "\"") << ">" << status << "</td></tr>\n";
  }
  o << "</tbody></table></section>\n";
}

void paperTables(std::ostream& o, const ReportModel& r) {
  o << "<section id=\"tables\"><h2>Tables</h2>\n<p class=\"note\">Mean &plusmn; sample std over the successful repeats, bootstrap 95&nbsp;% CI "
       "in brackets, then the frames registered of those asked for (and the repeats that succeeded, when some failed). The best of each "
       "row in bold, among the ranked cells: every repeat succeeded, none partial or diverged, registered within "
    << fixed(r.registered_margin, 2)
    << " of the row's best share (&Dagger;: not ranked). Hover a FAILED, PARTIAL, DIVERGED or &Dagger; cell for the reason; click a "
       "column heading to sort.</p>\n";
  for (const ReportTable& t : r.tables) {
    o << "<h3 id=\"t-" << esc(t.metric->key) << "\">" << esc(t.metric->heading()) << (t.metric->higher_is_better ? " &uarr;" : " &darr;")
      << "</h3>\n<table class=\"sortable paper\" data-metric=\"" << esc(t.metric->key) << "\"><thead><tr><th>dataset</th>";
    for (const auto& p : r.pipelines) o << "<th>" << esc(p) << "</th>";
    o << "</tr></thead><tbody>\n";
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      o << "<tr><td>" << esc(t.datasets[i]) << "</td>";
      for (const ReportCell& c : t.cells[i]) paperCell(o, c, *t.metric);
      o << "</tr>\n";
    }
    o << "</tbody></table>\n";
  }
  for (const RelativeTable& t : r.relative) {
    o << "<h3>" << esc(t.pipeline) << " relative to " << esc(t.reference) << "</h3>\n<table class=\"sortable relative\"><thead><tr><th>dataset</th>"
      << "<th>time</th><th>last pose</th><th>pairwise</th></tr></thead><tbody>\n";
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      o << "<tr><td>" << esc(t.datasets[i]) << "</td>";
      for (const RelativeCell& c : t.cells[i]) {
        if (c.value && !c.comparable)
          o << "<td class=\"unranked\" data-v=\"" << number(*c.value)
            << "\" title=\"not comparable (left out of the mean and the Wilcoxon test): " << esc(c.reason) << "\">" << fixed(*c.value, 4)
            << " <span class=\"unranked-mark\">&Dagger;</span></td>";
        else if (c.value)
          o << "<td data-v=\"" << number(*c.value) << "\">" << fixed(*c.value, 4) << "</td>";
        else if (c.failed)
          o << "<td class=\"failed\" title=\"" << esc(c.reason) << "\">FAILED</td>";
        else
          o << "<td class=\"na\">n/a</td>";
      }
      o << "</tr>\n";
    }
    o << "</tbody><tfoot><tr><th>mean</th>";
    for (const auto& m : t.means) o << "<td>" << (m ? fixed(*m, 4) : "n/a") << "</td>";
    o << "</tr></tfoot></table>\n";
    if (t.wilcoxon) o << "<p class=\"note\">" << esc(wilcoxonLine(t)) << "</p>\n";
    if (!t.wilcoxon_left_out.empty()) {
      std::string left;
      for (const auto& l : t.wilcoxon_left_out) left += (left.empty() ? "" : "; ") + l;
      o << "<p class=\"note\">Left out of the mean and the test: " << esc(left) << "</p>\n";
    }
  }
  o << "</section>\n";
}

std::string valueLabel(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

// Sweeps: per swept parameter, ATE against its value, one line per dataset (with several
// parameters, each point the best combination of the others at that value); the table of every
// combination with the best per dataset in bold.
void sweepsSection(std::ostream& o, const ReportModel& r) {
  if (r.sweeps.empty()) return;
  const MetricDef& m = *findMetric("ate_rmse");
  o << "<section id=\"sweeps\"><h2>Sweeps</h2>\n";
  for (const SweepView& v : r.sweeps) {
    o << "<h3>Sweep: " << esc(v.base) << "</h3>\n<div class=\"plots\">";
    for (const std::string& p : v.params) {
      std::vector<nlohmann::json> xs;
      for (const auto& c : v.values)
        if (std::find(xs.begin(), xs.end(), c[p]) == xs.end()) xs.push_back(c[p]);
      const bool numeric = std::all_of(xs.begin(), xs.end(), [](const nlohmann::json& x) { return x.is_number(); });
      std::sort(xs.begin(), xs.end(), [&](const nlohmann::json& a, const nlohmann::json& b) {
        return numeric ? a.get<double>() < b.get<double>() : valueLabel(a) < valueLabel(b);
      });
      SvgPlot plot;
      plot.title = v.base + (v.params.size() > 1 ? " (others at their best)" : "");
      plot.xlabel = p;
      plot.ylabel = m.heading();
      plot.id = "sweep-" + v.base + "-" + p;
      if (!numeric)
        for (const auto& x : xs) plot.xticks.push_back(valueLabel(x));
      for (std::size_t i = 0; i < v.datasets.size(); ++i) {
        SvgSeries ser;
        ser.label = v.datasets[i];
        for (std::size_t j = 0; j < xs.size(); ++j) {
          const double at = numeric ? xs[j].get<double>() : static_cast<double>(j);
          const ReportCell* best = nullptr;
          bool any = false;
          for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
            if (v.values[k][p] != xs[j]) continue;
            const ReportCell& c = v.cells[i][k];
            any = any || c.state != CellState::NotRun;
            if (v.sound[i][k] && (!best || c.mean < best->mean)) best = &c;
          }
          if (best) {
            ser.x.push_back(at);
            ser.y.push_back(best->mean);
            ser.lo.push_back(best->ci.lo);
            ser.hi.push_back(best->ci.hi);
          } else if (any) {
            ser.failed_x.push_back(at);  // failed, diverged or tracked too little at every combination
          }
        }
        plot.series.push_back(ser);
      }
      o << svgLinePlot(plot);
    }
    o << "</div>\n<table class=\"sortable sweep\"><thead><tr>";
    for (const auto& p : v.params) o << "<th>" << esc(p) << "</th>";
    for (const auto& d : v.datasets) o << "<th>" << esc(d) << "</th>";
    o << "</tr></thead><tbody>\n";
    for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
      o << "<tr title=\"" << esc(v.pipelines[k]) << "\">";
      for (const auto& p : v.params) o << "<td>" << esc(valueLabel(v.values[k][p])) << "</td>";
      for (std::size_t i = 0; i < v.datasets.size(); ++i) paperCell(o, v.cells[i][k], m);
      o << "</tr>\n";
    }
    o << "</tbody></table>\n<p class=\"note\">Best per dataset:";
    for (std::size_t i = 0; i < v.datasets.size(); ++i)
      o << (i ? ";" : "") << " " << esc(v.datasets[i]) << ": "
        << esc(v.best[i] < 0 ? std::string("none succeeded") : v.pipelines[static_cast<std::size_t>(v.best[i])]);
    o << "</p>\n";
  }
  o << "</section>\n";
}

// Robustness: per perturbation axis, ATE and registered fraction against the level, one line per
// pipeline, a ring where it breaks; the table with the break levels.
void robustnessSection(std::ostream& o, const ReportModel& r) {
  if (r.robustness.empty()) return;
  const MetricDef& ate = *findMetric("ate_rmse");
  const MetricDef& reg = *findMetric("registered");
  o << "<section id=\"robustness\"><h2>Robustness</h2>\n<p class=\"note\">Accuracy against the level of each perturbation (the others "
       "off). A pipeline breaks at the first level, by severity, where a repeat fails or diverges or it registers less than "
    << fixed(r.break_fraction, 2) << " of the frames (ringed; &#215;: failed, no value).</p>\n";
  for (const RobustnessView& v : r.robustness)
    for (const RobustnessCurve& c : v.curves) {
      o << "<h3>" << esc(v.base) << ": " << esc(c.axis) << "</h3>\n<div class=\"plots\">";
      for (int which = 0; which < 2; ++which) {
        SvgPlot plot;
        plot.title = v.base + ": " + (which == 0 ? ate.heading() : reg.heading()) + " vs " + c.axis;
        plot.xlabel = c.axis;
        plot.ylabel = which == 0 ? ate.heading() : reg.heading();
        plot.id = "robustness-" + v.base + "-" + c.axis + (which == 0 ? "-ate" : "-registered");
        plot.y_from_zero = which == 1;
        std::vector<std::size_t> order(c.levels.size());  // drawn by level, not by severity
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c.levels[a] < c.levels[b]; });
        for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
          SvgSeries ser;
          ser.label = v.pipelines[k];
          for (std::size_t i : order) {
            const ReportCell& cell = (which == 0 ? c.ate : c.registered)[i][k];
            if (cell.state == CellState::Value) {
              if (c.breaks[k] == static_cast<int>(i)) ser.break_point = static_cast<int>(ser.x.size());
              ser.x.push_back(c.levels[i]);
              ser.y.push_back(cell.mean);
              ser.lo.push_back(cell.ci.lo);
              ser.hi.push_back(cell.ci.hi);
            } else if (cell.state == CellState::Failed) {
              ser.failed_x.push_back(c.levels[i]);
              if (c.breaks[k] == static_cast<int>(i)) {
                ser.break_failed = true;
                ser.break_x = c.levels[i];
              }
            }
          }
          plot.series.push_back(ser);
        }
        o << svgLinePlot(plot);
      }
      o << "</div>\n<table class=\"robustness\"><thead><tr><th>" << esc(c.axis) << "</th>";
      for (const auto& p : v.pipelines) o << "<th>" << esc(p) << "</th>";
      o << "</tr></thead><tbody>\n";
      for (std::size_t i = 0; i < c.levels.size(); ++i) {
        o << "<tr><td title=\"" << esc(c.datasets[i]) << "\">" << esc(levelText(c.levels[i])) << "</td>";
        for (std::size_t k = 0; k < v.pipelines.size(); ++k) paperCell(o, c.ate[i][k], ate);
        o << "</tr>\n";
      }
      o << "</tbody><tfoot><tr><th>breaks at</th>";
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) o << "<td class=\"breaks\">" << esc(breakText(c, k)) << "</td>";
      o << "</tr></tfoot></table>\n";
    }
  o << "</section>\n";
}

void runsTable(std::ostream& o, const nlohmann::json& runs) {
  o << "<section id=\"runs\"><h2>Runs</h2>\n<div id=\"trajectories\"></div>\n"
       "<p class=\"note\">Click a run for its figures, stage times, log, files and plots.</p>\n"
       "<table class=\"sortable\" id=\"runs-table\"><thead><tr><th>dataset</th><th>pipeline</th><th>repeat</th><th>status</th>"
       "<th>ATE rmse (m)</th><th>wall time (s)</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& r = runs[i];
    const std::string status = r.value("status", "unknown");
    const bool diverged = r.contains("diverged"), partial = r.contains("partial");
    std::string ate = "n/a", wall = "n/a";
    for (const auto& f : r.value("figures", nlohmann::json::array())) {  // [key, heading, text]
      if (f[0] == "ate_rmse") ate = f[2];
      if (f[0] == "wall_time") wall = f[2];
    }
    const std::string why = diverged ? r["diverged"].get<std::string>() : partial ? r["partial"].get<std::string>() : r.value("error", std::string());
    o << "<tr class=\"run\" data-run=\"" << i << "\" tabindex=\"0\"><td>" << esc(r.value("dataset", "")) << "</td><td>"
      << esc(r.value("pipeline", "")) << "</td><td data-v=\"" << r.value("repeat", -1) << "\">" << r.value("repeat", -1) << "</td><td class=\""
      << (status != "ok" ? "failed"
          : diverged     ? "diverged"
          : partial      ? "partial"
                         : "")
      << "\"" << (why.empty() ? "" : " title=\"" + esc(why) + "\"") << ">"
      << esc(status != "ok" ? status
             : diverged     ? "diverged"
             : partial      ? "partial"
                            : "ok")
      << "</td>";
    for (const std::string& v : {ate, wall}) o << (v == "n/a" ? "<td class=\"na\">n/a" : "<td data-v=\"" + v + "\">" + v) << "</td>";
    o << "</tr>\n";
  }
  o << "</tbody></table>\n<div id=\"run-detail\" hidden></div></section>\n";
}

void manifestSection(std::ostream& o, const nlohmann::json& m) {
  o << "<section id=\"manifest\"><h2>Manifest</h2>\n<dl>";
  auto item = [&](const std::string& k, const nlohmann::json& v) {
    if (v.is_null()) return;
    o << "<dt>" << esc(k) << "</dt><dd>"
      << esc(v.is_string() ? v.get<std::string>() : v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)) << "</dd>";
  };
  auto at = [&](const char* ptr) {
    const nlohmann::json::json_pointer p(ptr);
    return m.contains(p) ? m[p] : nlohmann::json();
  };
  item("harness revision", at("/versions/git_revision"));
  item("config file", at("/config_file"));
  item("config hash", at("/config_hash"));
  item("repeats", at("/repeats"));
  item("machine", at("/machine"));
  item("executor", at("/executor"));
  item("evaluation", at("/evaluation"));
  item("versions", at("/versions"));
  item("packages", at("/packages"));
  o << "</dl></section>\n";
}

}  // namespace

std::string reportHtml(const ReportModel& r, const nlohmann::json& s, const HtmlPage& page) {
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    << "<title>" << esc(page.title) << "</title>\n<style>" << reportCss() << "</style></head>\n<body>\n<header><h1>" << esc(page.title)
    << "</h1><nav><a href=\"#overview\">Overview</a> <a href=\"#tables\">Tables</a> " << (r.sweeps.empty() ? "" : "<a href=\"#sweeps\">Sweeps</a> ")
    << (r.robustness.empty() ? "" : "<a href=\"#robustness\">Robustness</a> ") << "<a href=\"#runs\">Runs</a> <a href=\"#manifest\">Manifest</a>"
    << "</nav></header>\n<main>\n";
  if (!r.problems.empty()) {
    o << "<section id=\"problems\" class=\"problems\"><h2>Problems</h2><ul>";
    for (const auto& p : r.problems) o << "<li>" << esc(p) << "</li>";
    o << "</ul></section>\n";
  }
  overview(o, s);
  bool warned = false;
  for (const CellNote& n : r.notes) {
    if (n.warnings.empty()) continue;
    if (!warned)
      o << "<section id=\"warnings\" class=\"warnings\"><h2>Warnings</h2><p class=\"note\">The numbers are kept; read them with the warning.</p><ul>";
    warned = true;
    o << "<li>" << esc(n.dataset) << " / " << esc(n.pipeline) << ": " << esc(n.warnings) << "</li>";
  }
  if (warned) o << "</ul></section>\n";
  paperTables(o, r);
  sweepsSection(o, r);
  robustnessSection(o, r);
  runsTable(o, page.runs);
  manifestSection(o, page.manifest);
  o << "</main>\n<footer>Written by bench report. Rules for FAILED, n/a and DIVERGED: docs/metrics.md.</footer>\n"
    << "<script type=\"application/json\" id=\"bench-data\">" << scriptJson({{"runs", page.runs}, {"link_prefix", page.link_prefix}})
    << "</script>\n<script>" << reportScript() << "</script>\n</body></html>\n";
  return o.str();
}

std::string htmlReportOf(const std::string& run_dir, const nlohmann::json& summary, const std::string& link_prefix, const ModelOptions& o) {
  namespace fs = std::filesystem;
  HtmlPage page;
  page.link_prefix = link_prefix;
  try {
    page.manifest = readJsonFile((fs::path(run_dir) / "manifest.json").string());
  } catch (const std::exception&) {
    page.manifest = nlohmann::json::object();  // the manifest section stays empty; the summary lists the problem
  }
  if (!page.manifest.is_object()) page.manifest = nlohmann::json::object();  // a damaged manifest: the summary says so
  page.title = "bench: " + page.manifest.value("name", fs::path(run_dir).filename().string());
  if (fs::is_directory(fs::path(run_dir) / "runs")) page.runs = collectRunDetails(run_dir, page.manifest);
  return reportHtml(buildReport(summary, o), summary, page);
}

void writeHtmlReport(const std::string& run_dir, const nlohmann::json& summary) {
  writeFileAtomic((std::filesystem::path(run_dir) / "index.html").string(), htmlReportOf(run_dir, summary, ""));
}

}  // namespace bench
