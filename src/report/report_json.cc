#include "src/report/report_writers.h"

namespace bench {

std::string reportJson(const ReportModel& r) {
  nlohmann::json j = {{"tables", nlohmann::json::array()}, {"relative", nlohmann::json::array()}};
  for (const ReportTable& t : r.tables) {
    nlohmann::json table = {{"metric", t.metric->key},
                            {"title", t.metric->heading()},
                            {"higher_is_better", t.metric->higher_is_better},
                            {"rows", nlohmann::json::array()}};
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      nlohmann::json row = {{"dataset", t.datasets[i]}, {"cells", nlohmann::json::object()}};
      for (std::size_t k = 0; k < r.pipelines.size(); ++k) {
        const ReportCell& c = t.cells[i][k];
        if (c.state == CellState::Failed) row["cells"][r.pipelines[k]] = "failed";
        if (c.state != CellState::Value) continue;
        nlohmann::json v = {{"mean", c.mean}, {"std", c.std},   {"n", c.n},           {"ci95", {c.ci.lo, c.ci.hi}},         {"best", c.best},
                            {"ok", c.ok},     {"runs", c.runs}, {"ranked", c.ranked}, {"completeness", completenessNote(c)}};
        if (c.completeness.hasShare()) v["registered"] = c.completeness.share;
        if (c.completeness.expected > 0)
          v["frames"] = {{"registered_min", c.completeness.registered_min},
                         {"registered_max", c.completeness.registered_max},
                         {"expected", c.completeness.expected}};
        if (!c.ranked) v["not_ranked"] = c.unranked;
        if (c.diverged) v["diverged"] = c.reason;
        if (c.partial) v["partial"] = c.reason;
        row["cells"][r.pipelines[k]] = v;
      }
      table["rows"].push_back(row);
    }
    j["tables"].push_back(table);
  }
  for (const RelativeTable& t : r.relative) {
    nlohmann::json jr = {{"pipeline", t.pipeline}, {"reference", t.reference}, {"rows", nlohmann::json::array()}};
    for (std::size_t i = 0; i < t.datasets.size(); ++i) {
      nlohmann::json row = {{"dataset", t.datasets[i]}};
      for (std::size_t k = 0; k < relativeKeys().size(); ++k)
        if (t.cells[i][k].value) row[relativeKeys()[k]] = *t.cells[i][k].value;
      row["comparable"] = t.cells[i].empty() || t.cells[i][0].comparable;
      if (!row["comparable"].get<bool>()) row["not_comparable"] = t.cells[i][0].reason;
      jr["rows"].push_back(row);
    }
    if (t.wilcoxon) {
      const WilcoxonResult& w = *t.wilcoxon;
      jr["wilcoxon_ate"] = {{"pairs", t.wilcoxon_pairs}, {"n", w.n},           {"w_plus", w.w_plus}, {"w_minus", w.w_minus},
                            {"p_value", w.p_value},      {"effect", w.effect}, {"exact", w.exact}};
    }
    jr["wilcoxon_left_out"] = t.wilcoxon_left_out;
    j["relative"].push_back(jr);
  }
  j["sweeps"] = nlohmann::json::array();
  for (const SweepView& v : r.sweeps) {
    nlohmann::json sv = {{"base", v.base},
                         {"params", v.params},
                         {"metric", "ate_rmse"},
                         {"combinations", nlohmann::json::array()},
                         {"best", nlohmann::json::object()}};
    for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
      nlohmann::json c = {{"pipeline", v.pipelines[k]}, {"values", v.values[k]}, {"cells", nlohmann::json::object()}};
      for (std::size_t i = 0; i < v.datasets.size(); ++i) {
        const ReportCell& x = v.cells[i][k];
        if (x.state == CellState::Failed) c["cells"][v.datasets[i]] = "failed";
        if (x.state == CellState::Value)
          c["cells"][v.datasets[i]] = {{"mean", x.mean},
                                       {"std", x.std},
                                       {"n", x.n},
                                       {"ci95", {x.ci.lo, x.ci.hi}},
                                       {"sound", v.sound[i][k] != 0},
                                       {"ok", x.ok},
                                       {"runs", x.runs},
                                       {"completeness", completenessNote(x)},
                                       {"not_ranked", x.ranked ? std::string() : x.unranked}};
      }
      sv["combinations"].push_back(c);
    }
    for (std::size_t i = 0; i < v.datasets.size(); ++i)
      sv["best"][v.datasets[i]] = v.best[i] < 0 ? std::string("none succeeded") : v.pipelines[static_cast<std::size_t>(v.best[i])];
    j["sweeps"].push_back(sv);
  }
  j["robustness"] = nlohmann::json::array();
  auto cellJson = [](const ReportCell& x) -> nlohmann::json {
    if (x.state == CellState::Failed) return "failed";
    if (x.state != CellState::Value) return nullptr;
    return {{"mean", x.mean},
            {"std", x.std},
            {"n", x.n},
            {"ci95", {x.ci.lo, x.ci.hi}},
            {"ok", x.ok},
            {"runs", x.runs},
            {"diverged", x.diverged},
            {"partial", x.partial},
            {"completeness", completenessNote(x)}};
  };
  for (const RobustnessView& v : r.robustness) {
    nlohmann::json rv = {{"base", v.base}, {"break_fraction", r.break_fraction}, {"pipelines", v.pipelines}, {"axes", nlohmann::json::array()}};
    for (const RobustnessCurve& c : v.curves) {
      nlohmann::json a = {{"axis", c.axis}, {"levels", c.levels}, {"datasets", c.datasets}, {"pipelines", nlohmann::json::object()}};
      for (std::size_t k = 0; k < v.pipelines.size(); ++k) {
        nlohmann::json p = {{"ate_rmse", nlohmann::json::array()}, {"registered", nlohmann::json::array()}};
        for (std::size_t i = 0; i < c.levels.size(); ++i) {
          p["ate_rmse"].push_back(cellJson(c.ate[i][k]));
          p["registered"].push_back(cellJson(c.registered[i][k]));
        }
        p["breaks_at"] = c.breaks[k] < 0 ? nlohmann::json(nullptr) : nlohmann::json(c.levels[static_cast<std::size_t>(c.breaks[k])]);
        p["why"] = c.why[k];
        a["pipelines"][v.pipelines[k]] = p;
      }
      rv["axes"].push_back(a);
    }
    j["robustness"].push_back(rv);
  }
  nlohmann::json notes = nlohmann::json::array();
  for (const CellNote& n : r.notes)
    notes.push_back({{"dataset", n.dataset},
                     {"pipeline", n.pipeline},
                     {"failed", n.failed},
                     {"diverged", n.diverged},
                     {"partial", n.partial},
                     {"warnings", n.warnings}});
  j["notes"] = notes;
  j["registered_margin"] = r.registered_margin;
  return j.dump(2) + "\n";
}

}  // namespace bench
