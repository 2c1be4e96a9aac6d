// slam_bench._bench: the harness's evaluator and its figures' table for Python (pybind11).
// evaluate() is `bench eval --gt --est --json` in-process: the same reader, the same option table
// (each keyword an option's config key or its bench eval flag, '-' and '.' written '_'), the same
// evaluator and the same JSON, so the figures are the CLI's to the last bit.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>
#include <utility>
#include <vector>

#include "src/io/eval_options.h"
#include "src/io/evaluate_files.h"
#include "src/io/metrics_json.h"
#include "src/results/metric_defs.h"
#include "src/util/error.h"

namespace py = pybind11;

namespace {

std::string pythonName(std::string s) {
  for (char& c : s)
    if (c == '-' || c == '.') c = '_';
  return s;
}

// The option a keyword names: its config key first (alignment, rpe_delta), else its flag (align,
// delta_unit).
const std::vector<bench::OptionInfo>& evalOptions() {
  static const std::vector<bench::OptionInfo> options = bench::evalOptionTable().describe(bench::EvalOptions());
  return options;
}

const bench::OptionInfo* optionNamed(const std::string& name) {
  for (const bench::OptionInfo& e : evalOptions())
    if (pythonName(e.key) == name) return &e;
  for (const bench::OptionInfo& e : evalOptions())
    if (!e.flag.empty() && pythonName(e.flag) == name) return &e;
  return nullptr;
}

py::object fromJson(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

nlohmann::json toJson(const py::handle& v) { return nlohmann::json::parse(py::module_::import("json").attr("dumps")(v).cast<std::string>()); }

py::dict evaluate(const std::string& gt, const std::string& est, const std::string& gt_format, const std::string& est_format,
                  const std::string& gt_times, const std::string& est_times, long long expected_frames, const py::kwargs& options) {
  std::vector<std::pair<const bench::OptionInfo*, nlohmann::json>> set;
  for (const auto& [k, v] : options) {
    const std::string name = py::str(k);
    const bench::OptionInfo* e = optionNamed(name);
    if (!e) {
      std::string known;
      for (const bench::OptionInfo& o : evalOptions()) known += (known.empty() ? "" : ", ") + pythonName(o.key);
      throw py::type_error("evaluate() has no option '" + name + "' (" + known + ")");
    }
    set.emplace_back(e, toJson(v));
  }
  if (expected_frames < 0) throw py::value_error("expected_frames must be >= 0");
  bench::FilesEvaluation r;
  {
    py::gil_scoped_release unlocked;  // reading and evaluating need no Python
    r = bench::evaluateFiles({gt, gt_format, gt_times}, {est, est_format, est_times}, [&](bench::EvalOptions& o) {
      for (const auto& [e, value] : set) {
        try {
          bench::evalOptionTable().set(o, e->key, value);
        } catch (const bench::InputError& x) {
          throw bench::InputError({}, pythonName(e->key), x.message());
        }
      }
      o.expected_frames = static_cast<std::size_t>(expected_frames);
    });
  }
  py::dict out = fromJson(bench::evalToJson(r.result, r.options));
  if (!r.warnings.empty()) {
    const py::module_ warnings = py::module_::import("warnings");
    for (const std::string& w : r.warnings) warnings.attr("warn")(w);
  }
  return out;
}

py::list metricKeys() {
  py::list out;
  for (const bench::MetricDef& m : bench::summaryMetrics()) {
    py::dict d;
    d["key"] = m.key;
    d["title"] = m.title;
    d["unit"] = m.unit;
    d["pointer"] = m.pointer;
    d["higher_is_better"] = m.higher_is_better;
    d["gate"] = std::string(bench::gateName(m.gate));
    out.append(d);
  }
  return out;
}

}  // namespace

PYBIND11_MODULE(_bench, m) {
  m.doc() = "The bench harness's evaluator (bench eval) and its figures' table, in-process.";
  py::register_exception<bench::Error>(m, "BenchError", PyExc_ValueError);
  m.def("evaluate", &evaluate, py::arg("gt"), py::arg("est"), py::kw_only(), py::arg("gt_format") = "auto", py::arg("est_format") = "auto",
        py::arg("gt_times") = "", py::arg("est_times") = "", py::arg("expected_frames") = 0,
        "evaluate(gt, est, *, gt_format='auto', est_format='auto', gt_times='', est_times='', expected_frames=0, **options) -> dict\n\n"
        "The dict `bench eval --gt GT --est EST --json` prints. Options: the evaluation options by config key or bench eval flag "
        "(alignment='se3', n_to_align=100, rpe_delta=1.0, rpe_unit='m', association='tum', ...); bench params evaluation lists them.");
  m.def("metric_keys", &metricKeys, "The summary's figures: key, title, unit, JSON pointer into metrics.json, direction and gate.");
}
