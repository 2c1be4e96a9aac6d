#include "src/report/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "src/report/statistics.h"
#include "src/report/summary.h"
#include "src/util/error.h"

namespace bench {
namespace {

// The tables of the comparison paper, in its order, then the harness's own blocks.
const char* const kTables[] = {"last_translation", "last_yaw", "last_pitch", "last_roll", "pairwise_translation", "pairwise_yaw",
                               "pairwise_pitch", "pairwise_roll", "wall_time", "ate_rmse", "rpe_translation", "rpe_rotation",
                               "registered", "c2m_within_0.1", "c2m_mean", "model_tracked", "losses",
                               "corrections", "ms_per_frame"};

const nlohmann::json* cell(const nlohmann::json& s, const std::string& d, const std::string& p) {
  for (const auto& r : s.at("rows"))
    if (r.at("dataset") == d && r.at("pipeline") == p) return &r;
  return nullptr;
}

bool higherIsBetter(const std::string& key) {
  return key == "registered" || key == "model_tracked" || key == "corrections" || key.rfind("c2m_within", 0) == 0;
}

struct Value {
  bool present = false, failed = false;
  double mean = 0, std = 0;
  int n = 0;
  Interval ci;
};

Value valueOf(const nlohmann::json& s, const std::string& d, const std::string& p, const std::string& key, std::uint64_t seed) {
  Value v;
  const nlohmann::json* c = cell(s, d, p);
  if (!c) return v;
  v.present = true;
  if (c->value("ok", 0) == 0) {
    v.failed = true;
    return v;
  }
  if (!c->at("metrics").contains(key)) {
    v.present = false;
    return v;
  }
  const auto& m = c->at("metrics").at(key);
  v.mean = m.at("mean");
  v.std = m.at("std");
  v.n = m.at("n");
  const std::vector<double> vals = m.at("values").get<std::vector<double>>();
  v.ci = bootstrapMeanCI(vals, seed);
  return v;
}

std::string fmt(double x, int prec) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", prec, x);
  return b;
}

}  // namespace

ReportFormat parseReportFormat(const std::string& s) {
  if (s == "md" || s == "markdown") return ReportFormat::Markdown;
  if (s == "csv") return ReportFormat::Csv;
  if (s == "latex" || s == "tex") return ReportFormat::Latex;
  if (s == "json") return ReportFormat::Json;
  throw Error("--format must be md, csv, latex or json, not '" + s + "'");
}

std::string renderReport(const nlohmann::json& s, const ReportOptions& o) {
  const std::vector<std::string> datasets = s.at("datasets").get<std::vector<std::string>>();
  const std::vector<std::string> pipelines = s.at("pipelines").get<std::vector<std::string>>();
  if (pipelines.empty()) throw Error("the results folder has no runs to report");
  const std::string ref = o.reference.empty() ? pipelines.front() : o.reference;
  if (std::find(pipelines.begin(), pipelines.end(), ref) == pipelines.end()) throw Error("--reference: no pipeline '" + ref + "' in the results");
  nlohmann::json json = {{"tables", nlohmann::json::array()}};
  std::ostringstream out;
  auto esc = [](std::string x) {  // LaTeX
    std::string r;
    for (char c : x) r += (c == '_' || c == '%' || c == '&' || c == '#') ? std::string("\\") + c : std::string(1, c);
    return r;
  };
  for (const char* key : kTables) {
    const MetricDef* m = findMetric(key);
    if (!m) continue;
    bool any = false;
    for (const auto& d : datasets)
      for (const auto& p : pipelines) any = any || valueOf(s, d, p, key, o.seed).present;
    if (!any) continue;
    const std::string title = m->title + (m->unit.empty() ? "" : " (" + m->unit + ")");
    nlohmann::json table = {{"metric", key}, {"title", title}, {"rows", nlohmann::json::array()}};
    if (o.format == ReportFormat::Markdown) {
      out << "\n## " << title << "\n\n| dataset |";
      for (const auto& p : pipelines) out << " " << p << " |";
      out << "\n|---|";
      for (std::size_t i = 0; i < pipelines.size(); ++i) out << "---:|";
      out << "\n";
    } else if (o.format == ReportFormat::Latex) {
      out << "\n% " << title << "\n\\begin{table}[t]\n\\centering\n\\caption{" << esc(title) << "}\n\\begin{tabular}{l" << std::string(pipelines.size(), 'r')
          << "}\n\\toprule\nDataset";
      for (const auto& p : pipelines) out << " & " << esc(p);
      out << " \\\\\n\\midrule\n";
    } else if (o.format == ReportFormat::Csv) {
      out << "\n# " << title << "\ndataset";
      for (const auto& p : pipelines) out << "," << p << "," << p << "_std";
      out << "\n";
    }
    for (const auto& d : datasets) {
      std::vector<Value> vals;
      int best = -1;
      for (std::size_t k = 0; k < pipelines.size(); ++k) {
        vals.push_back(valueOf(s, d, pipelines[k], key, o.seed));
        const Value& v = vals.back();
        if (!v.present || v.failed) continue;
        if (best < 0 || (higherIsBetter(key) ? v.mean > vals[static_cast<std::size_t>(best)].mean : v.mean < vals[static_cast<std::size_t>(best)].mean))
          best = static_cast<int>(k);
      }
      nlohmann::json jrow = {{"dataset", d}, {"cells", nlohmann::json::object()}};
      if (o.format == ReportFormat::Markdown) out << "| " << d << " |";
      if (o.format == ReportFormat::Latex) out << esc(d);
      if (o.format == ReportFormat::Csv) out << d;
      for (std::size_t k = 0; k < pipelines.size(); ++k) {
        const Value& v = vals[k];
        std::string text;
        if (!v.present) text = "n/a";  // not measured: no figure, never a zero
        else if (v.failed) text = "FAILED";
        else {
          text = fmt(v.mean, m->precision);
          if (v.n > 1) {
            text += (o.format == ReportFormat::Latex ? " $\\pm$ " : " ± ") + fmt(v.std, m->precision);
            if (o.format == ReportFormat::Markdown) text += " [" + fmt(v.ci.lo, m->precision) + ", " + fmt(v.ci.hi, m->precision) + "]";
          }
        }
        const bool is_best = static_cast<int>(k) == best && pipelines.size() > 1;
        if (o.format == ReportFormat::Markdown) out << " " << (is_best ? "**" + text + "**" : text) << " |";
        if (o.format == ReportFormat::Latex) out << " & " << (is_best ? "\\textbf{" + text + "}" : (v.failed ? "\\textit{failed}" : text));
        if (o.format == ReportFormat::Csv) {
          if (v.present && !v.failed) out << "," << v.mean << "," << v.std;
          else out << "," << (v.failed ? "FAILED" : "") << ",";
        }
        if (v.failed) jrow["cells"][pipelines[k]] = "failed";
        else if (v.present)
          jrow["cells"][pipelines[k]] = {{"mean", v.mean}, {"std", v.std}, {"n", v.n}, {"ci95", {v.ci.lo, v.ci.hi}}, {"best", is_best}};
      }
      if (o.format == ReportFormat::Markdown) out << "\n";
      if (o.format == ReportFormat::Latex) out << " \\\\\n";
      if (o.format == ReportFormat::Csv) out << "\n";
      table["rows"].push_back(jrow);
    }
    if (o.format == ReportFormat::Latex) out << "\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    json["tables"].push_back(table);
  }

  // Relative table (the paper's Table X): (other - reference) / reference, with a mean row.
  const char* const rel_keys[] = {"wall_time", "last_translation", "pairwise_translation"};
  nlohmann::json relative = nlohmann::json::array();
  for (const auto& p : pipelines) {
    if (p == ref) continue;
    if (o.format == ReportFormat::Markdown)
      out << "\n## Relative to " << ref << ": " << p << "\n\n| dataset | time | last pose | pairwise |\n|---|---:|---:|---:|\n";
    if (o.format == ReportFormat::Latex)
      out << "\n\\begin{table}[t]\n\\centering\n\\caption{" << esc(p) << " relative to " << esc(ref)
          << "}\n\\begin{tabular}{lrrr}\n\\toprule\nDataset & Time & Last pose & Pairwise \\\\\n\\midrule\n";
    double sums[3] = {0, 0, 0};
    int counts[3] = {0, 0, 0};
    nlohmann::json jr = {{"pipeline", p}, {"reference", ref}, {"rows", nlohmann::json::array()}};
    for (const auto& d : datasets) {
      std::string cells[3];
      nlohmann::json jrow = {{"dataset", d}};
      for (int k = 0; k < 3; ++k) {
        const Value a = valueOf(s, d, p, rel_keys[k], o.seed), b = valueOf(s, d, ref, rel_keys[k], o.seed);
        if (!a.present || !b.present || a.failed || b.failed || b.mean == 0) {
          cells[k] = (a.failed || b.failed) ? "FAILED" : "n/a";
          continue;
        }
        const double rel = (a.mean - b.mean) / b.mean;
        cells[k] = fmt(rel, 4);
        sums[k] += rel;
        ++counts[k];
        jrow[rel_keys[k]] = rel;
      }
      jr["rows"].push_back(jrow);
      if (o.format == ReportFormat::Markdown) out << "| " << d << " | " << cells[0] << " | " << cells[1] << " | " << cells[2] << " |\n";
      if (o.format == ReportFormat::Latex) out << esc(d) << " & " << cells[0] << " & " << cells[1] << " & " << cells[2] << " \\\\\n";
      if (o.format == ReportFormat::Csv) out << "relative," << p << "," << d << "," << cells[0] << "," << cells[1] << "," << cells[2] << "\n";
    }
    std::string means[3];
    for (int k = 0; k < 3; ++k) means[k] = counts[k] ? fmt(sums[k] / counts[k], 4) : "n/a";
    if (o.format == ReportFormat::Markdown) out << "| **mean** | " << means[0] << " | " << means[1] << " | " << means[2] << " |\n";
    if (o.format == ReportFormat::Latex)
      out << "\\midrule\nMean & " << means[0] << " & " << means[1] << " & " << means[2] << " \\\\\n\\bottomrule\n\\end{tabular}\n\\end{table}\n";
    relative.push_back(jr);

    // Is p really more accurate than the reference? Paired over the datasets where both succeeded.
    std::vector<double> x, y;
    for (const auto& d : datasets) {
      const Value a = valueOf(s, d, p, "ate_rmse", o.seed), b = valueOf(s, d, ref, "ate_rmse", o.seed);
      if (a.present && b.present && !a.failed && !b.failed) {
        x.push_back(a.mean);
        y.push_back(b.mean);
      }
    }
    if (!x.empty()) {
      const WilcoxonResult w = wilcoxonSignedRank(x, y);
      jr["wilcoxon_ate"] = {{"pairs", x.size()}, {"n", w.n}, {"w_plus", w.w_plus}, {"w_minus", w.w_minus}, {"p_value", w.p_value},
                            {"effect", w.effect}, {"exact", w.exact}};
      relative.back() = jr;
      if (o.format == ReportFormat::Markdown || o.format == ReportFormat::Latex) {
        char b[256];
        std::snprintf(b, sizeof b, "\n%sWilcoxon signed-rank on ATE over %zu datasets (%s - %s): W+ %.1f, W- %.1f, p = %.4f%s, effect (rank-biserial) %.2f\n",
                      o.format == ReportFormat::Latex ? "% " : "", x.size(), p.c_str(), ref.c_str(), w.w_plus, w.w_minus, w.p_value,
                      w.exact ? " (exact)" : "", w.effect);
        out << b;
      }
    }
  }
  json["relative"] = relative;
  if (o.format == ReportFormat::Json) return json.dump(2) + "\n";
  std::string head = o.format == ReportFormat::Markdown ? "# Report: " + s.value("run_dir", std::string()) + "\n" : "";
  if (o.format == ReportFormat::Latex) head = "% generated by bench report; needs \\usepackage{booktabs}\n";
  return head + out.str();
}

}  // namespace bench
