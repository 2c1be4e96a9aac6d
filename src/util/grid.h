#pragma once
// Every combination of named lists (a grid): what a pipeline's `sweep:` and a dataset's
// `perturb_mode: grid` expand into.
#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

namespace bench {

// Each of `start` (objects) times every value of each list of `lists` (name -> array), in the
// lists' name order: [{..., a: a0, b: b0}, {..., a: a0, b: b1}, ...]. Throws
// std::invalid_argument "NAME: more than MAX combinations" past `max`.
std::vector<nlohmann::json> gridCombinations(const nlohmann::json& lists, std::vector<nlohmann::json> start, std::size_t max);

}  // namespace bench
