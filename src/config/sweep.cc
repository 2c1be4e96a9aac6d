#include "src/config/sweep.h"

#include <cctype>
#include <stdexcept>

#include "src/util/grid.h"

namespace bench {
namespace {

void checkList(const std::string& key, const nlohmann::json& v) {
  if (!v.is_array() || v.empty()) throw std::invalid_argument(key + ": must be a non-empty list of values");
  for (const auto& x : v) {
    if (!x.is_number() && !x.is_string() && !x.is_boolean()) throw std::invalid_argument(key + ": values must be numbers, text or true/false");
    // The value is part of the pipeline's name, hence of its run folders.
    if (x.is_string())
      for (unsigned char c : x.get<std::string>())
        if (!std::isalnum(c) && c != '_' && c != '.' && c != '+' && c != '-')
          throw std::invalid_argument(key + ": text values may hold only letters, digits and _ . + - (they name run folders)");
  }
}

std::string valueText(const nlohmann::json& v) { return v.is_string() ? v.get<std::string>() : v.dump(); }

}  // namespace

std::vector<nlohmann::json> sweepCombinations(const nlohmann::json& grid, const nlohmann::json& zip, std::size_t max) {
  std::vector<nlohmann::json> out = {nlohmann::json::object()};
  if (zip.is_object() && !zip.empty()) {
    std::size_t n = 0;
    for (const auto& [k, v] : zip.items()) {
      checkList("zip." + k, v);
      if (n == 0)
        n = v.size();
      else if (v.size() != n)
        throw std::invalid_argument("zip." + k + ": has " + std::to_string(v.size()) + " values, the other zip lists " + std::to_string(n));
    }
    out.assign(n, nlohmann::json::object());
    for (const auto& [k, v] : zip.items())
      for (std::size_t i = 0; i < n; ++i) out[i][k] = v[i];
  }
  if (grid.is_object()) {
    for (const auto& [k, v] : grid.items()) {
      checkList("sweep." + k, v);
      if (zip.is_object() && zip.contains(k)) throw std::invalid_argument("sweep." + k + ": is in zip too");
    }
    try {
      out = gridCombinations(grid, std::move(out), max);
    } catch (const std::invalid_argument&) {
      throw std::invalid_argument("sweep: more than " + std::to_string(max) + " combinations");
    }
  }
  return out;
}

std::string sweepName(const std::string& base, const nlohmann::json& combination) {
  std::string s = base + "[";
  bool first = true;
  for (const auto& [k, v] : combination.items()) {  // nlohmann's objects iterate in name order
    s += (first ? "" : ",") + k + "=" + valueText(v);
    first = false;
  }
  return s + "]";
}

}  // namespace bench
