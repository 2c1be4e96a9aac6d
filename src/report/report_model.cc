#include "src/report/report_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>

#include "datasets/perturbation.h"
#include "src/report/summary.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

std::string joinedReasons(const nlohmann::json& list, const char* field) {
  std::string out;
  for (const auto& f : list) {
    std::string e = f.value(field, std::string());
    std::replace(e.begin(), e.end(), '\n', ' ');
    out += (out.empty() ? "" : "; ") + ("#" + std::to_string(f.value("repeat", -1)) + ": " + e);
  }
  return out;
}

// `seed` of the bootstrap CI; none: the cell's mean alone is needed (relative tables, Wilcoxon).
ReportCell cellOf(const nlohmann::json& s, const std::string& d, const std::string& p, const std::string& key,
                  std::optional<std::uint64_t> seed = std::nullopt) {
  ReportCell c;
  const nlohmann::json* row = summaryRow(s, d, p);
  if (!row) return c;  // NotRun
  c.ok = row->value("ok", 0);
  c.runs = row->value("runs", 0);
  c.completeness = completenessOf(*row);
  const nlohmann::json none = nlohmann::json::array();
  const nlohmann::json& failures = row->contains("failures") ? (*row)["failures"] : none;
  const nlohmann::json& diverged = row->contains("diverged") && (*row)["diverged"].is_array() ? (*row)["diverged"] : none;
  const nlohmann::json& partial = row->contains("partial") && (*row)["partial"].is_array() ? (*row)["partial"] : none;
  if (c.ok == 0) {
    c.state = CellState::Failed;
    c.reason = joinedReasons(failures, "error");
    return c;
  }
  if (!row->at("metrics").contains(key)) {
    c.state = CellState::NotMeasured;
    return c;
  }
  const auto& m = row->at("metrics").at(key);
  c.state = CellState::Value;
  c.mean = m.at("mean");
  c.std = m.at("std");
  c.n = m.at("n");
  if (seed && m.contains("values"))
    c.ci = bootstrapMeanCI(m.at("values").get<std::vector<double>>(), *seed);
  else
    c.ci = {c.mean, c.mean};
  c.diverged = !diverged.empty();
  c.partial = !partial.empty();
  if (c.diverged) c.reason = "diverged " + joinedReasons(diverged, "reason");
  if (c.partial) c.reason += (c.reason.empty() ? "" : "; ") + std::string("partial ") + joinedReasons(partial, "reason");
  if (!failures.empty()) c.reason += (c.reason.empty() ? "" : "; ") + std::string("failed ") + joinedReasons(failures, "error");
  return c;
}

std::string shareText(const CellCompleteness& c) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3f", c.share);
  return c.expected > 0 ? completenessText(CellCompleteness{c.ok, c.ok, c.expected, c.registered_min, c.registered_max, c.share}) + " (" + b + ")"
                        : std::string(b);
}

// Why a cell with figures may not be the best of anything ("" when it may): a failed, partial
// or diverged repeat, or a registered share more than `margin` below `best_share`.
std::string unrankedWhy(const ReportCell& c, double best_share, double margin) {
  if (c.ok < c.runs) return std::to_string(c.runs - c.ok) + " of " + std::to_string(c.runs) + " repeats failed";
  if (c.partial) return "partial (too little to align)";
  if (c.diverged) return "diverged";
  if (c.completeness.hasShare() && best_share >= 0 && c.completeness.share < best_share - margin - 1e-12) {
    char b[160];
    std::snprintf(b, sizeof b, " against the best %.3f (margin %.2f)", best_share, margin);
    return "registered " + shareText(c.completeness) + b;
  }
  return "";
}

// Ranks the cells of one row (a dataset across pipelines, or across a sweep's combinations):
// which may be its best, and why the others may not.
void rankRow(std::vector<ReportCell>& row, double margin) {
  double best_share = -1;
  for (const ReportCell& c : row)
    if (c.ok > 0 && c.completeness.hasShare()) best_share = std::max(best_share, c.completeness.share);
  for (ReportCell& c : row) {
    if (c.state != CellState::Value && c.state != CellState::NotMeasured) continue;
    c.unranked = unrankedWhy(c, best_share, margin);
    c.ranked = c.unranked.empty();
  }
}

// Why two cells' figures may not be compared in a relative table or a paired test ("" when they
// may): either side failed a repeat, was partial or diverged, or their registered shares differ
// by more than `margin`.
std::string incomparableWhy(const ReportCell& a, const std::string& pa, const ReportCell& b, const std::string& pb, double margin) {
  for (const auto& [c, name] : {std::pair<const ReportCell*, const std::string*>{&a, &pa}, {&b, &pb}}) {
    const std::string why = unrankedWhy(*c, -1, margin);
    if (!why.empty()) return *name + ": " + why;
  }
  if (a.completeness.hasShare() && b.completeness.hasShare() && std::abs(a.completeness.share - b.completeness.share) > margin + 1e-12) {
    char b2[64];
    std::snprintf(b2, sizeof b2, " (margin %.2f)", margin);
    return pa + " registered " + shareText(a.completeness) + ", " + pb + " " + shareText(b.completeness) + b2;
  }
  return "";
}

// How far a level is from doing nothing: factors (identity 1) by their log, others by distance.
double severity(const std::string& axis, double level) {
  const PerturbAxis* a = findPerturbAxis(axis);
  if (a && a->identity == 1) return std::abs(std::log(level));
  return std::abs(level - (a ? a->identity : 0));
}

std::vector<RobustnessView> robustnessViews(const nlohmann::json& s, const std::vector<std::string>& datasets,
                                            const std::vector<std::string>& pipelines, std::uint64_t seed, double break_fraction) {
  std::vector<RobustnessView> out;
  std::map<std::string, std::map<std::string, nlohmann::json>> family;  // base -> dataset -> levels
  for (const auto& row : s.at("rows"))
    if (row.contains("perturbation") && row["perturbation"].is_object() && row["perturbation"].contains("levels"))
      family[row["perturbation"].value("base", "")][row.value("dataset", "")] = row["perturbation"]["levels"];
  for (const std::string& d : datasets) {  // in the order of each family's first dataset
    std::string base;
    for (const auto& [b, members] : family)
      if (members.count(d)) base = b;
    if (base.empty() || std::any_of(out.begin(), out.end(), [&](const RobustnessView& v) { return v.base == base; })) continue;
    RobustnessView v;
    v.base = base;
    const auto& members = family[base];
    for (const std::string& p : pipelines)
      for (const auto& [m, l] : members)
        if (summaryRow(s, m, p)) {
          v.pipelines.push_back(p);
          break;
        }
    std::set<std::string> axes;
    for (const auto& [m, l] : members)
      for (const auto& [k, x] : l.items()) axes.insert(k);
    for (const std::string& axis : axes) {
      RobustnessCurve c;
      c.axis = axis;
      std::vector<std::pair<double, std::string>> on;  // (level, dataset) with the other axes at their identity
      for (const auto& [m, l] : members) {
        bool others = l.contains(axis);
        for (const auto& [k, x] : l.items()) {
          const PerturbAxis* a = findPerturbAxis(k);
          if (k != axis && (!a || !x.is_number() || x.get<double>() != a->identity)) others = false;
        }
        if (others && l[axis].is_number()) on.emplace_back(l[axis].get<double>(), m);
      }
      std::sort(on.begin(), on.end(), [&](const auto& a, const auto& b) {
        const double sa = severity(axis, a.first), sb = severity(axis, b.first);
        return sa != sb ? sa < sb : a.first < b.first;
      });
      if (on.size() < 2) continue;  // a curve needs two levels
      for (const auto& [level, m] : on) {
        c.levels.push_back(level);
        c.datasets.push_back(m);
        std::vector<ReportCell> ate, reg;
        for (const std::string& p : v.pipelines) {
          ate.push_back(cellOf(s, m, p, "ate_rmse", seed));
          reg.push_back(cellOf(s, m, p, "registered", seed));
        }
        c.ate.push_back(ate);
        c.registered.push_back(reg);
      }
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
        int at = -1;
        std::string why;
        for (std::size_t i = 0; i < c.levels.size() && at < 0; ++i) {
          const ReportCell& a = c.ate[i][k];
          const ReportCell& r = c.registered[i][k];
          if (a.state == CellState::NotRun) continue;
          char b[200];
          if (a.state == CellState::Failed || a.ok < a.runs) {
            why = a.ok == 0 ? "failed" : std::to_string(a.runs - a.ok) + " of " + std::to_string(a.runs) + " repeats failed";
          } else if (a.diverged) {
            why = "diverged";
          } else if (a.partial) {
            why = "partial";
          } else if (r.state == CellState::Value && r.mean < break_fraction) {
            std::snprintf(b, sizeof b, "registered %.3g < %.3g", r.mean, break_fraction);
            why = b;
          } else if (r.state != CellState::Value) {
            why = "no registered fraction";
          } else {
            continue;
          }
          at = static_cast<int>(i);
        }
        c.breaks.push_back(at);
        c.why.push_back(why);
      }
      v.curves.push_back(std::move(c));
    }
    if (!v.curves.empty()) out.push_back(std::move(v));
  }
  return out;
}

}  // namespace

const std::vector<std::string>& relativeKeys() {
  static const std::vector<std::string> k = {"wall_time", "last_translation", "pairwise_translation"};
  return k;
}

ReportModel buildReport(const nlohmann::json& s, const ModelOptions& o) {
  const std::uint64_t seed = o.seed;
  const double break_fraction = o.break_fraction, margin = o.registered_margin;
  const std::string& reference = o.reference;
  ReportModel r;
  r.break_fraction = break_fraction;
  r.registered_margin = margin;
  r.run_dir = s.value("run_dir", std::string());
  r.datasets = s.at("datasets").get<std::vector<std::string>>();
  r.pipelines = s.at("pipelines").get<std::vector<std::string>>();
  if (s.contains("problems")) r.problems = s.at("problems").get<std::vector<std::string>>();
  const std::string ref = reference.empty() ? (r.pipelines.empty() ? "" : r.pipelines.front()) : reference;
  if (!ref.empty() && std::find(r.pipelines.begin(), r.pipelines.end(), ref) == r.pipelines.end())
    throw Error("--reference: no pipeline '" + ref + "' in the results");

  for (const auto& row : s.at("rows")) {
    CellNote n{row.value("dataset", ""), row.value("pipeline", ""), "", "", "", ""};
    if (row.contains("failures")) n.failed = joinedReasons(row["failures"], "error");
    if (row.contains("diverged") && row["diverged"].is_array()) n.diverged = joinedReasons(row["diverged"], "reason");
    if (row.contains("partial") && row["partial"].is_array()) n.partial = joinedReasons(row["partial"], "reason");
    if (row.contains("warnings") && row["warnings"].is_array()) n.warnings = joinedReasons(row["warnings"], "warning");
    if (!n.failed.empty() || !n.diverged.empty() || !n.partial.empty() || !n.warnings.empty()) r.notes.push_back(n);
  }
  for (const std::string& key : o.keys) {
    ReportTable t;
    t.metric = findMetric(key);
    if (!t.metric) continue;
    bool any = false;
    for (const auto& d : r.datasets) {
      std::vector<ReportCell> row;
      for (std::size_t k = 0; k < r.pipelines.size(); ++k) {
        row.push_back(cellOf(s, d, r.pipelines[k], key, seed));
        any = any || row.back().state == CellState::Value;
      }
      rankRow(row, margin);
      int best = -1;
      for (std::size_t k = 0; k < row.size(); ++k) {
        const ReportCell& c = row[k];
        if (c.state != CellState::Value || !c.ranked) continue;
        const double bm = best < 0 ? 0 : row[static_cast<std::size_t>(best)].mean;
        if (best < 0 || (t.metric->higher_is_better ? c.mean > bm : c.mean < bm)) best = static_cast<int>(k);
      }
      if (best >= 0 && r.pipelines.size() > 1) row[static_cast<std::size_t>(best)].best = true;
      t.datasets.push_back(d);
      t.cells.push_back(row);
    }
    // A table with at least one figure (failed cells alone would repeat in every table; the
    // overview and the notes list them).
    if (any) r.tables.push_back(std::move(t));
  }

  // Sweeps: the combinations of each entry, in the matrix's pipeline order.
  for (const std::string& p : r.pipelines) {
    const nlohmann::json* sweep = nullptr;
    for (const auto& row : s.at("rows"))
      if (row.value("pipeline", "") == p && row.contains("sweep") && row["sweep"].is_object()) sweep = &row["sweep"];
    if (!sweep) continue;
    const std::string base = sweep->value("base", "");
    auto v = std::find_if(r.sweeps.begin(), r.sweeps.end(), [&](const SweepView& x) { return x.base == base; });
    if (v == r.sweeps.end()) {
      r.sweeps.push_back(SweepView{});
      v = r.sweeps.end() - 1;
      v->base = base;
      const nlohmann::json params = sweep->value("params", nlohmann::json::object());
      for (const auto& [k, x] : params.items()) v->params.push_back(k);
    }
    v->pipelines.push_back(p);
    v->values.push_back(sweep->value("params", nlohmann::json::object()));
  }
  for (SweepView& v : r.sweeps) {
    const MetricDef* ate = findMetric("ate_rmse");
    for (const std::string& d : r.datasets) {
      std::vector<ReportCell> row;
      std::vector<char> sound;
      int best = -1;
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) row.push_back(cellOf(s, d, v.pipelines[k], "ate_rmse", seed));
      rankRow(row, margin);  // among the combinations: every repeat, and registered near the best of them
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
        ReportCell& c = row[k];
        // The best setting is one that tracked: a low ATE over a fifth of the frames is not better.
        const ReportCell reg = cellOf(s, d, v.pipelines[k], "registered");
        if (c.ranked && reg.state == CellState::Value && reg.mean < break_fraction) {
          c.ranked = false;
          c.unranked = "registered " + shareText(c.completeness) + " below " + fixed(break_fraction, 2);
        }
        sound.push_back(c.state == CellState::Value && c.ranked);
        if (!sound.back()) continue;
        if (best < 0 ||
            (ate->higher_is_better ? c.mean > row[static_cast<std::size_t>(best)].mean : c.mean < row[static_cast<std::size_t>(best)].mean))
          best = static_cast<int>(k);
      }
      if (std::all_of(row.begin(), row.end(), [](const ReportCell& c) { return c.state == CellState::NotRun; })) continue;
      if (best >= 0) row[static_cast<std::size_t>(best)].best = true;
      v.datasets.push_back(d);
      v.cells.push_back(row);
      v.sound.push_back(sound);
      v.best.push_back(best);
    }
  }

  r.robustness = robustnessViews(s, r.datasets, r.pipelines, seed, break_fraction);

  for (const auto& p : r.pipelines) {
    if (p == ref) continue;
    RelativeTable rt;
    rt.pipeline = p;
    rt.reference = ref;
    std::vector<double> sums(relativeKeys().size(), 0.0);
    std::vector<int> counts(relativeKeys().size(), 0);
    for (const auto& d : r.datasets) {
      std::vector<RelativeCell> row;
      for (std::size_t k = 0; k < relativeKeys().size(); ++k) {
        const ReportCell a = cellOf(s, d, p, relativeKeys()[k]), b = cellOf(s, d, ref, relativeKeys()[k]);
        RelativeCell rc;
        if (a.state == CellState::Value && b.state == CellState::Value && b.mean != 0) {
          rc.value = (a.mean - b.mean) / b.mean;
          rc.reason = incomparableWhy(a, p, b, ref, margin);
          rc.comparable = rc.reason.empty();
          if (rc.comparable) {
            sums[k] += *rc.value;
            ++counts[k];
          }
        } else {
          rc.failed = a.state == CellState::Failed || b.state == CellState::Failed;
          if (a.state == CellState::Failed) rc.reason = p + " failed " + a.reason;
          if (b.state == CellState::Failed) rc.reason += (rc.reason.empty() ? "" : "; ") + ref + " failed " + b.reason;
        }
        row.push_back(rc);
      }
      rt.datasets.push_back(d);
      rt.cells.push_back(row);
    }
    for (std::size_t k = 0; k < relativeKeys().size(); ++k) rt.means.push_back(counts[k] ? std::optional<double>(sums[k] / counts[k]) : std::nullopt);
    std::vector<double> x, y;
    for (const auto& d : r.datasets) {
      const ReportCell a = cellOf(s, d, p, "ate_rmse"), b = cellOf(s, d, ref, "ate_rmse");
      if (a.state != CellState::Value || b.state != CellState::Value) continue;
      const std::string why = incomparableWhy(a, p, b, ref, margin);
      if (!why.empty()) {
        rt.wilcoxon_left_out.push_back(d + ": " + why);
        continue;
      }
      x.push_back(a.mean);
      y.push_back(b.mean);
    }
    rt.wilcoxon_pairs = x.size();
    if (!x.empty()) rt.wilcoxon = wilcoxonSignedRank(x, y);
    r.relative.push_back(std::move(rt));
  }
  return r;
}

}  // namespace bench
