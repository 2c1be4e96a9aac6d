#pragma once
// The evaluation options in one table (#14): each option's config key (in `evaluation:`; rpe.X is
// X inside `rpe:`), `bench eval` flag, type, default, range or choices, unit and doc. Reading a
// config block (errors name file:line:key), the flags of `bench eval`, the JSON a run keeps (and
// its identity), `bench params evaluation` and docs/params.md all come from it. Checks across
// options stay in EvalOptions::validate (src/core/evaluate.h), which the evaluator always runs.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "src/core/evaluate.h"
#include "src/util/option_table.h"

namespace bench {

// The table: key (rpe.X is X inside `rpe:`), flag, type, default, range, unit and doc of each
// option. Options marked alwaysWritten are in a run's JSON even at their default (a run's
// identity was made with them); the others only when not the default, so that runs made before
// an option existed keep their identity (and --resume keeps them).
const OptionTable<EvalOptions>& evalOptionTable();

// A config's `evaluation:` block (with its keys' lines): errors name the key; the checks across
// options follow.
EvalOptions readEvalOptions(Params& block);
nlohmann::json evalOptionsToJson(const EvalOptions& o);
EvalOptions evalOptionsFromJson(const nlohmann::json& j);
// A flag's text as the JSON value the table reads: a number when it is one, else the text.
nlohmann::json flagValue(const std::string& text);
std::vector<OptionInfo> describeEvalOptions();

}  // namespace bench
