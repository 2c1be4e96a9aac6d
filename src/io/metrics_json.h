#pragma once
// The evaluator's figures as JSON (the keys of metrics.json) and as a readable table.
#include <nlohmann/json.hpp>
#include <string>

#include "src/core/evaluate.h"

namespace bench {

nlohmann::json statsToJson(const Stats& s);
nlohmann::json evalToJson(const EvalResult& r, const EvalOptions& o);
std::string evalToText(const EvalResult& r, const EvalOptions& o);

}  // namespace bench
