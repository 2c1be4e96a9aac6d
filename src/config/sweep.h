#pragma once
// Parameter sweeps: a pipeline entry's `sweep:` (a grid: every combination of its lists) and
// `zip:` (paired lists, one combination per position) expand into one pipeline per combination,
// named deterministically: sfm[max_keypoints=4000,ratio=0.7] (parameters in name order).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bench {

// The combinations (each a JSON object parameter -> value): the zip positions times the grid.
// Throws std::invalid_argument naming the parameter when a list is empty, not a list of numbers,
// strings or booleans, when zip lists differ in length, or past `max` combinations.
std::vector<nlohmann::json> sweepCombinations(const nlohmann::json& grid, const nlohmann::json& zip, std::size_t max = 10000);

// "base[k1=v1,k2=v2]" with the parameters in name order and values as written (0.7, 4000, true,
// text).
std::string sweepName(const std::string& base, const nlohmann::json& combination);

}  // namespace bench
