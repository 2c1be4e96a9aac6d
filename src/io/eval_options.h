#pragma once
// The evaluation options in one table (#14): each option's config key (in `evaluation:`; rpe.X is
// X inside `rpe:`), `bench eval` flag, type, default, range or choices, unit and doc. Reading a
// config block (errors name file:line:key), the flags of `bench eval`, the JSON a run keeps (and
// its identity), `bench params evaluation` and docs/params.md all come from it. Checks across
// options stay in EvalOptions::validate (src/core/evaluate.h), which the evaluator always runs.
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/evaluate.h"
#include "src/util/option_table.h"

namespace bench {

struct EvalOption {
  std::string key;   // "alignment", "rpe.delta"
  std::string flag;  // bench eval --FLAG; "" when the option has none
  std::string type;  // choice, number, integer, boolean, list, text
  std::string range, unit, doc;
  // Always in the JSON (a run's identity was made with it); the others only when not the default,
  // so that runs made before an option existed keep their identity (and --resume keeps them).
  bool always = false;
  // From a JSON value (a config's, a flag's text parsed as JSON when it is a number, or the run's
  // JSON); throws std::invalid_argument with a message that starts with what the value must be.
  std::function<void(EvalOptions&, const nlohmann::json&)> set;
  std::function<nlohmann::json(const EvalOptions&)> get;
};

const std::vector<EvalOption>& evalOptionTable();

// A config's `evaluation:` block as JSON with each key's "file:line" (and the `rpe:` block's):
// errors name the key; the checks across options follow.
EvalOptions readEvalOptions(const nlohmann::json& block, const std::string& where, const std::map<std::string, std::string>& lines,
                            const std::map<std::string, std::string>& rpe_lines);
nlohmann::json evalOptionsToJson(const EvalOptions& o);
EvalOptions evalOptionsFromJson(const nlohmann::json& j);
// A flag's text as the JSON value the table reads: a number when it is one, else the text.
nlohmann::json flagValue(const std::string& text);
std::vector<OptionInfo> describeEvalOptions();
std::string evalOptionDefault(const EvalOption& e);  // "sim3", "0.01", "(none)"

}  // namespace bench
