#include <algorithm>
#include <cstdio>
#include <sstream>

#include "src/report/report_writers.h"
#include "src/util/text.h"

namespace bench {

std::string valueText(const ReportCell& c, const MetricDef& m, const std::string& pm) {
  std::string t = fixed(c.mean, m.precision);
  if (c.n > 1) t += pm + fixed(c.std, m.precision);
  return t;
}

std::string mdText(const std::string& s) {
  // A table cell on one line: the characters Markdown would read escaped, the ones HTML would
  // read as markup as entities (xmlEscape), line breaks as spaces.
  std::string r;
  r.reserve(s.size());
  for (char c : s) {
    if (c == '|' || c == '\\' || c == '`') {
      r += '\\';
      r += c;
    } else if (c == '\n' || c == '\r') {
      r += ' ';
    } else if (c == '<' || c == '>' || c == '&') {
      r += xmlEscape(std::string(1, c));
    } else {
      r += c;
    }
  }
  return r;
}

std::string completenessNote(const ReportCell& c) { return completenessText(c.completeness); }

std::string repeatMarks(const ReportCell& c) { return std::string(c.partial ? " (PARTIAL)" : "") + (c.diverged ? " (DIVERGED)" : ""); }

std::vector<std::string> unrankedLines(const ReportModel& m, const ReportTable& t) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < t.datasets.size(); ++i)
    for (std::size_t k = 0; k < t.cells[i].size(); ++k)
      if (t.cells[i][k].state == CellState::Value && !t.cells[i][k].ranked)
        out.push_back(t.datasets[i] + " / " + m.pipelines[k] + ": " + t.cells[i][k].unranked);
  return out;
}

std::string wilcoxonLine(const RelativeTable& t) {
  if (!t.wilcoxon) return "";
  const WilcoxonResult& w = *t.wilcoxon;
  char b[512];
  std::snprintf(b, sizeof b, "Wilcoxon signed-rank on ATE over %zu datasets (%s - %s): W+ %.1f, W- %.1f, p = %.4f%s, effect (rank-biserial) %.2f",
                t.wilcoxon_pairs, t.pipeline.c_str(), t.reference.c_str(), w.w_plus, w.w_minus, w.p_value, w.exact ? " (exact)" : "", w.effect);
  return b;
}

std::string levelText(double level) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", level);
  return b;
}

std::string breakText(const RobustnessCurve& c, std::size_t k) {
  if (c.breaks[k] < 0) return "none up to " + c.axis + "=" + levelText(c.levels.back());
  return c.axis + "=" + levelText(c.levels[static_cast<std::size_t>(c.breaks[k])]) + " (" + c.why[k] + ")";
}

namespace {
std::string relativeText(const RelativeCell& c) { return c.value ? fixed(*c.value, 4) + (c.comparable ? "" : " ‡") : (c.failed ? "FAILED" : "n/a"); }

// A value cell as the report shows it: figure ± spread [CI] (what it reconstructed) (marks), ‡
// when it may not be the best; bold when it is.
std::string reportCellText(const ReportCell& c, const MetricDef& m, bool with_ci) {
  if (c.state != CellState::Value) return c.state == CellState::Failed ? "FAILED" : c.state == CellState::NotRun ? "not run" : "n/a";
  std::string text = valueText(c, m, " ± ");
  if (with_ci && c.n > 1) text += " [" + fixed(c.ci.lo, m.precision) + ", " + fixed(c.ci.hi, m.precision) + "]";
  const std::string note = completenessNote(c);
  if (!note.empty()) text += " (" + note + ")";
  text += repeatMarks(c);
  if (!c.ranked) text += " ‡";
  return c.best ? "**" + text + "**" : text;
}

void unrankedList(std::ostream& o, const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  o << "\n‡ not ranked (never the best of its row):\n";
  for (const auto& l : lines) o << "- " << mdText(l) << "\n";
}

// "## heading" and the head of a datasets x pipelines table.
void tableHead(std::ostream& o, const std::string& heading, const std::vector<std::string>& pipelines) {
  o << "\n## " << heading << "\n\n| dataset |";
  for (const auto& p : pipelines) o << " " << p << " |";
  o << "\n|---|";
  for (std::size_t i = 0; i < pipelines.size(); ++i) o << "---:|";
  o << "\n";
}
}  // namespace

std::string reportMarkdown(const ReportModel& r) {
  std::ostringstream out;
  out << "# Report: " << r.run_dir
      << "\n\nEach cell: the mean over the successful repeats ± sample std [bootstrap 95 % CI], then the frames "
         "registered of those asked for and, when some failed, the repeats that succeeded. In bold the best of the row among the ranked "
         "cells: every repeat succeeded, none partial or diverged, and registered within "
      << fixed(r.registered_margin, 2) << " of the row's best share (‡: not ranked, why below; docs/metrics.md).\n";
  for (const ReportTable& t : r.tables) {
    tableHead(out, t.metric->heading(), r.pipelines);
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << "| " << t.datasets[i] << " |";
      for (const ReportCell& c : t.cells[i]) out << " " << reportCellText(c, *t.metric, true) << " |";  // n/a: no figure, never a zero
      out << "\n";
    }
  }
  {  // the cells left out of every table's best, once (the reasons are the cell's, not the metric's)
    std::vector<std::string> lines;
    for (const ReportTable& t : r.tables)
      for (const std::string& l : unrankedLines(r, t))
        if (std::find(lines.begin(), lines.end(), l) == lines.end()) lines.push_back(l);
    unrankedList(out, lines);
  }
  for (const RelativeTable& t : r.relative) {
    out << "\n## Relative to " << t.reference << ": " << t.pipeline << "\n\n| dataset | time | last pose | pairwise |\n|---|---:|---:|---:|\n";
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << "| " << t.datasets[i] << " |";
      for (const RelativeCell& c : t.cells[i]) out << " " << relativeText(c) << " |";
      out << "\n";
    }
    out << "| **mean** |";
    for (const auto& m : t.means) out << " " << (m ? fixed(*m, 4) : "n/a") << " |";
    out << "\n";
    std::vector<std::string> apart;
    for (std::size_t i = 0; i < t.datasets.size(); ++i)
      if (!t.cells[i].empty() && t.cells[i][0].value && !t.cells[i][0].comparable) apart.push_back(t.datasets[i] + ": " + t.cells[i][0].reason);
    if (!apart.empty()) {
      out << "\n‡ not comparable (left out of the mean and the Wilcoxon test):\n";
      for (const auto& l : apart) out << "- " << mdText(l) << "\n";
    }
    if (t.wilcoxon) out << "\n" << wilcoxonLine(t) << "\n";
  }
  for (const SweepView& v : r.sweeps) {
    const MetricDef& m = *findMetric("ate_rmse");
    out << "\n## Sweep: " << v.base << " (" << m.heading() << ")\n\n|";
    for (const auto& p : v.params) out << " " << p << " |";
    for (const auto& d : v.datasets) out << " " << d << " |";
    out << "\n|";
    for (std::size_t i = 0; i < v.params.size() + v.datasets.size(); ++i) out << "---:|";
    out << "\n";
    for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
      out << "|";
      for (const auto& p : v.params)
        out << " " << mdText(v.values[k][p].is_string() ? v.values[k][p].get<std::string>() : v.values[k][p].dump()) << " |";
      for (std::size_t i = 0; i < v.datasets.size(); ++i) out << " " << reportCellText(v.cells[i][k], m, true) << " |";
      out << "\n";
    }
    std::vector<std::string> apart;
    for (std::size_t i = 0; i < v.datasets.size(); ++i)
      for (std::size_t k = 0; k < v.pipelines.size(); ++k)
        if (v.cells[i][k].state == CellState::Value && !v.cells[i][k].ranked)
          apart.push_back(v.datasets[i] + " / " + v.pipelines[k] + ": " + v.cells[i][k].unranked);
    unrankedList(out, apart);
    out << "\nBest per dataset:";
    for (std::size_t i = 0; i < v.datasets.size(); ++i)
      out << (i ? ";" : "") << " " << v.datasets[i] << ": " << (v.best[i] < 0 ? "none succeeded" : v.pipelines[static_cast<std::size_t>(v.best[i])]);
    out << "\n";
  }
  for (const RobustnessView& v : r.robustness) {
    const MetricDef& m = *findMetric("ate_rmse");
    out << "\n## Robustness: " << v.base << " (" << m.heading() << ", registered fraction in brackets; broken: a repeat failed or diverged, "
        << "or registered < " << levelText(r.break_fraction) << ")\n";
    for (const RobustnessCurve& c : v.curves) {
      out << "\n### " << c.axis << "\n\n| " << c.axis << " |";
      for (const auto& p : v.pipelines) out << " " << p << " |";
      out << "\n|---:|";
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) out << "---:|";
      out << "\n";
      for (std::size_t i = 0; i < c.levels.size(); ++i) {
        out << "| " << levelText(c.levels[i]) << " |";
        for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
          const ReportCell& a = c.ate[i][k];
          const ReportCell& g = c.registered[i][k];
          std::string text = a.state == CellState::Failed ? "FAILED" : a.state == CellState::NotRun ? "not run" : "n/a";
          if (a.state == CellState::Value) text = valueText(a, m, " ± ") + repeatMarks(a);
          if (g.state == CellState::Value) text += " (" + fixed(g.mean, 2) + ")";
          out << " " << (c.breaks[k] == static_cast<int>(i) ? "**" + text + "**" : text) << " |";
        }
        out << "\n";
      }
      out << "\nBreaks at:";
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) out << (k ? ";" : "") << " " << v.pipelines[k] << ": " << breakText(c, k);
      out << "\n";
    }
  }
  if (!r.notes.empty()) out << "\n## Failed, partial, diverged and warned-of runs\n\n";
  for (const CellNote& n : r.notes) {
    if (!n.failed.empty()) out << "- " << n.dataset << " / " << n.pipeline << " failed " << mdText(n.failed) << "\n";
    if (!n.diverged.empty()) out << "- " << n.dataset << " / " << n.pipeline << " diverged " << mdText(n.diverged) << "\n";
    if (!n.partial.empty()) out << "- " << n.dataset << " / " << n.pipeline << " partial " << mdText(n.partial) << "\n";
    if (!n.warnings.empty()) out << "- " << n.dataset << " / " << n.pipeline << " warning " << mdText(n.warnings) << "\n";
  }
  for (const auto& p : r.problems) out << "\n- problem: " << mdText(p) << "\n";
  return out.str();
}

std::string metricTablesMarkdown(const ReportModel& r) {
  std::ostringstream o;
  o << "# Tables: datasets x pipelines\n";
  for (const ReportTable& t : r.tables) {
    tableHead(o, t.metric->heading(), r.pipelines);
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      o << "| " << t.datasets[i] << " |";
      for (const ReportCell& c : t.cells[i]) {
        std::string text = c.state == CellState::NotRun ? "not run" : c.state == CellState::Failed ? "FAILED" : "n/a";
        if (c.state == CellState::Value) {
          const std::string note = completenessNote(c);
          text = valueText(c, *t.metric, " ± ") + (note.empty() ? "" : " (" + note + ")") + repeatMarks(c);
        }
        o << " " << text << " |";
      }
      o << "\n";
    }
  }
  o << "\nEach figure: the mean over the successful repeats (± sample std), with the frames they registered of those asked for "
       "and, when some failed, how many repeats succeeded (docs/metrics.md).\n";
  bool warned = false;
  for (const CellNote& n : r.notes) {
    if (n.warnings.empty()) continue;
    if (!warned) o << "\n## Warnings (numbers kept; read them with the warning)\n\n";
    warned = true;
    o << "- " << n.dataset << " / " << n.pipeline << ": " << mdText(n.warnings) << "\n";
  }
  return o.str();
}

}  // namespace bench
