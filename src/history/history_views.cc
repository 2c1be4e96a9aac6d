#include "src/history/history_views.h"

#include <cstdio>
#include <sstream>

#include "src/html/page_assets.h"
#include "src/html/svg_plot.h"
#include "src/util/text.h"

namespace bench {
namespace {

std::string value(const MetricDef& m, double v) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", m.precision + 1, v);
  return b;
}

std::string percent(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%+.1f %%", 100 * x);
  return b;
}

std::string repeatsText(const HistoryPoint& p) {
  std::string s = std::to_string(p.ok) + "/" + std::to_string(p.repeats);
  if (p.diverged) s += ", " + std::to_string(p.diverged) + " diverged";
  if (p.partial) s += ", " + std::to_string(p.partial) + " partial";
  return s;
}

std::string figureText(const CellHistory& h, const HistoryPoint& p) {
  if (!p.mean) return p.ok == 0 ? "FAILED: " + clip(p.failure, 80) : "not measured";
  std::string s = value(h.metric, *p.mean);
  if (p.values.size() > 1) s += " [" + value(h.metric, p.min) + ", " + value(h.metric, p.max) + "]";
  return s;
}

std::string shortRevision(const std::string& r) { return r.size() > 12 ? r.substr(0, 12) : r; }

}  // namespace

std::string historyText(const std::vector<CellHistory>& cells) {
  std::ostringstream o;
  if (cells.empty()) o << "(no runs recorded for this selection)\n";
  for (const CellHistory& h : cells) {
    o << h.dataset << "/" << h.pipeline << " - " << h.metric.heading() << ", " << h.points.size() << " session" << (h.points.size() == 1 ? "" : "s");
    if (h.unstable) o << "  UNSTABLE: " << h.unstable_why;
    o << "\n";
    for (const HistoryPoint& p : h.points) {
      char line[512];
      std::snprintf(line, sizeof line, "  %-20s  %-12s  %-18s  %-34s  %-14s", p.started_utc.c_str(), shortRevision(p.revision).c_str(),
                    repeatsText(p).c_str(), figureText(h, p).c_str(), p.step ? ("STEP " + percent(p.change)).c_str() : "");
      std::string l = line;
      for (std::size_t i = 0; i < p.changes.size(); ++i) l += (i ? "; " : "") + p.changes[i];
      while (!l.empty() && l.back() == ' ') l.pop_back();
      o << l << "\n";
    }
    o << "\n";
  }
  return o.str();
}

std::string historyHtml(const std::vector<CellHistory>& cells, const std::string& title, const std::string& database) {
  std::ostringstream o;
  const auto esc = [](const std::string& s) { return xmlEscape(s); };
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><meta name=\"viewport\" content=\"width=device-width\">"
    << "<title>" << esc(title) << "</title>\n<style>" << reportCss() << "</style></head>\n<body>\n<header><h1>" << esc(title)
    << "</h1><nav><a href=\"#cells\">Cells</a></nav></header>\n<main>\n";
  int unstable = 0, steps = 0;
  for (const CellHistory& h : cells) {
    unstable += h.unstable;
    for (const HistoryPoint& p : h.points) steps += p.step;
  }
  o << "<p class=\"note\">From " << esc(database) << ": " << cells.size() << " cell" << (cells.size() == 1 ? "" : "s") << ", " << steps << " step"
    << (steps == 1 ? "" : "s") << " beyond the noise, " << unstable << " unstable. A step is a session whose figure moved beyond "
    << "both the gate's floor and 3.5 robust standard deviations of the sessions before it (docs/metrics.md, \"The gate and noise\"); "
    << "the band is each session's range over its repeats; &#215; a session in which no repeat succeeded.</p>\n";
  o << "<section id=\"cells\">\n";
  int k = 0;
  for (const CellHistory& h : cells) {
    const std::string id = "cell-" + std::to_string(k++);
    o << "<section class=\"cell\" id=\"" << id << "\"><h2>" << esc(h.dataset + " / " + h.pipeline) << "</h2>\n";
    if (h.unstable) o << "<p class=\"unstable\"><strong>Unstable</strong>: " << esc(h.unstable_why) << "</p>\n";
    SvgPlot plot;
    plot.title = h.metric.heading();
    plot.xlabel = "session";
    plot.ylabel = h.metric.unit;
    plot.id = id + "-plot";
    plot.width = std::max(480.0, std::min(1100.0, 40.0 * static_cast<double>(h.points.size())));
    SvgSeries s;
    s.label = h.dataset + "/" + h.pipeline;
    for (std::size_t i = 0; i < h.points.size(); ++i) {
      const HistoryPoint& p = h.points[i];
      plot.xticks.push_back(p.started_utc.substr(5, 5));  // MM-DD
      if (!p.mean) {
        s.failed_x.push_back(static_cast<double>(i));
        continue;
      }
      s.x.push_back(static_cast<double>(i));
      s.y.push_back(*p.mean);
      s.lo.push_back(p.min);
      s.hi.push_back(p.max);
      if (p.step) {
        std::string why = "step " + percent(p.change);
        for (const std::string& c : p.changes) why += "; " + c;
        plot.marks.push_back({static_cast<double>(i) - 0.5, why});
      }
    }
    plot.series.push_back(s);
    o << svgLinePlot(plot) << "\n";
    o << "<table class=\"history sortable\"><thead><tr><th>session</th><th>revision</th><th>repeats</th><th>" << esc(h.metric.heading())
      << "</th><th>step</th><th>what changed</th></tr></thead><tbody>\n";
    for (const HistoryPoint& p : h.points) {
      std::string changes;
      for (std::size_t i = 0; i < p.changes.size(); ++i) changes += (i ? "<br>" : "") + esc(p.changes[i]);
      o << "<tr" << (p.step ? " class=\"step\"" : "") << "><td>" << esc(p.started_utc) << "</td><td>" << esc(shortRevision(p.revision)) << "</td><td>"
        << esc(repeatsText(p)) << "</td><td"
        << (p.mean ? " data-v=\"" + value(h.metric, *p.mean) + "\"" : " class=\"failed\" title=\"" + esc(p.failure) + "\"") << ">"
        << esc(figureText(h, p)) << "</td><td>" << (p.step ? "<strong>" + esc(percent(p.change)) + "</strong>" : "") << "</td><td class=\"changes\">"
        << changes << "</td></tr>\n";
    }
    o << "</tbody></table></section>\n";
  }
  o << "</section>\n</main>\n<script>" << reportScript() << "</script>\n</body></html>\n";
  return o.str();
}

}  // namespace bench
