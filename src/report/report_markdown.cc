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
std::string relativeText(const RelativeCell& c) { return c.value ? fixed(*c.value, 4) : (c.failed ? "FAILED" : "n/a"); }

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
  out << "# Report: " << r.run_dir << "\n";
  for (const ReportTable& t : r.tables) {
    tableHead(out, t.metric->heading(), r.pipelines);
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      out << "| " << t.datasets[i] << " |";
      for (const ReportCell& c : t.cells[i]) {
        std::string text = c.state == CellState::Failed ? "FAILED" : "n/a";  // not measured: no figure, never a zero
        if (c.state == CellState::Value) {
          text = valueText(c, *t.metric, " ± ");
          if (c.n > 1) text += " [" + fixed(c.ci.lo, t.metric->precision) + ", " + fixed(c.ci.hi, t.metric->precision) + "]";
          if (c.diverged) text += " (DIVERGED)";
        }
        out << " " << (c.best ? "**" + text + "**" : text) << " |";
      }
      out << "\n";
    }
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
      for (const auto& p : v.params) out << " " << (v.values[k][p].is_string() ? v.values[k][p].get<std::string>() : v.values[k][p].dump()) << " |";
      for (std::size_t i = 0; i < v.datasets.size(); ++i) {
        const ReportCell& c = v.cells[i][k];
        std::string text = c.state == CellState::Failed ? "FAILED" : c.state == CellState::NotRun ? "not run" : "n/a";
        if (c.state == CellState::Value) {
          text = valueText(c, m, " ± ");
          if (c.n > 1) text += " [" + fixed(c.ci.lo, m.precision) + ", " + fixed(c.ci.hi, m.precision) + "]";
          if (c.diverged) text += " (DIVERGED)";
        }
        out << " " << (c.best ? "**" + text + "**" : text) << " |";
      }
      out << "\n";
    }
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
          if (a.state == CellState::Value) text = valueText(a, m, " ± ") + (a.diverged ? " (DIVERGED)" : "");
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
  if (!r.notes.empty()) out << "\n## Failed, diverged and warned-of runs\n\n";
  for (const CellNote& n : r.notes) {
    if (!n.failed.empty()) out << "- " << n.dataset << " / " << n.pipeline << " failed " << n.failed << "\n";
    if (!n.diverged.empty()) out << "- " << n.dataset << " / " << n.pipeline << " diverged " << n.diverged << "\n";
    if (!n.warnings.empty()) out << "- " << n.dataset << " / " << n.pipeline << " warning " << n.warnings << "\n";
  }
  for (const auto& p : r.problems) out << "\n- problem: " << p << "\n";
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
        if (c.state == CellState::Value) text = valueText(c, *t.metric, " ± ") + (c.diverged ? " (DIVERGED)" : "");
        o << " " << text << " |";
      }
      o << "\n";
    }
  }
  bool warned = false;
  for (const CellNote& n : r.notes) {
    if (n.warnings.empty()) continue;
    if (!warned) o << "\n## Warnings (numbers kept; read them with the warning)\n\n";
    warned = true;
    o << "- " << n.dataset << " / " << n.pipeline << ": " << n.warnings << "\n";
  }
  return o.str();
}

}  // namespace bench
