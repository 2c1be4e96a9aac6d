#include "src/util/grid.h"

#include <stdexcept>
#include <string>

namespace bench {

std::vector<nlohmann::json> gridCombinations(const nlohmann::json& lists, std::vector<nlohmann::json> out, std::size_t max) {
  for (const auto& [k, v] : lists.items()) {
    std::vector<nlohmann::json> next;
    for (const auto& c : out)
      for (const auto& x : v) {
        nlohmann::json d = c;
        d[k] = x;
        next.push_back(std::move(d));
        if (next.size() > max) throw std::invalid_argument(k + ": more than " + std::to_string(max) + " combinations");
      }
    out = std::move(next);
  }
  return out;
}

}  // namespace bench
