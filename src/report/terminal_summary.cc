#include "src/report/terminal_summary.h"

#include <algorithm>
#include <sstream>
#include <vector>

#include "src/results/metric_defs.h"
#include "src/report/summary.h"
#include "src/util/text.h"

namespace bench {
namespace {

std::string figure(const nlohmann::json& row, const char* key, const std::string& unit) {
  if (row.value("ok", 0) == 0) return "FAILED";
  if (!row.contains("metrics") || !row["metrics"].contains(key)) return "n/a";
  const auto& m = row["metrics"][key];
  std::string t = fixed(m.value("mean", 0.0), findMetric(key)->precision);
  if (m.value("n", 0) > 1) t += " ± " + fixed(m.value("std", 0.0), findMetric(key)->precision);
  return t + unit;
}

std::size_t width(const std::string& s) {  // characters on screen (UTF-8 continuation bytes do not count)
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;
  return n;
}

}  // namespace

std::string terminalSummary(const nlohmann::json& s) {
  std::vector<std::vector<std::string>> lines = {{"dataset", "pipeline", "runs", "ATE", "ATE filled", "registered", "wall", "status"}};
  std::vector<std::string> notes;
  for (const auto& row : s.value("rows", nlohmann::json::array())) {
    const int ok = row.value("ok", 0), runs = row.value("runs", 0);
    const auto diverged = row.value("diverged", nlohmann::json::array());
    const std::string cell = row.value("dataset", "") + " / " + row.value("pipeline", "");
    for (const auto& f : row.value("failures", nlohmann::json::array()))
      notes.push_back("  " + cell + " #" + std::to_string(f.value("repeat", -1)) + " failed: " + clip(f.value("error", std::string()), 160));
    for (const auto& d : diverged)
      notes.push_back("  " + cell + " #" + std::to_string(d.value("repeat", -1)) + " diverged: " + clip(d.value("reason", std::string()), 160));
    for (const auto& d : row.value("partial", nlohmann::json::array()))
      notes.push_back("  " + cell + " #" + std::to_string(d.value("repeat", -1)) + " partial: " + clip(d.value("reason", std::string()), 200));
    // The registered share as frames (13/16) next to the errors: a cell that reconstructed less
    // never reads like one that reconstructed all.
    const CellCompleteness c = completenessOf(row);
    const std::string registered =
        c.expected > 0 ? (c.registered_min == c.registered_max ? std::to_string(c.registered_min)
                                                               : std::to_string(c.registered_min) + "-" + std::to_string(c.registered_max)) +
                             "/" + std::to_string(c.expected)
                       : figure(row, "registered", "");
    lines.push_back({row.value("dataset", ""), row.value("pipeline", ""), std::to_string(ok) + "/" + std::to_string(runs),
                     figure(row, "ate_rmse", " m"), figure(row, "ate_complete", " m"), ok == 0 ? "FAILED" : registered,
                     figure(row, "wall_time", " s"), cellStatus(row)});
  }
  std::vector<std::size_t> w(lines.front().size(), 0);
  for (const auto& l : lines)
    for (std::size_t k = 0; k < l.size(); ++k) w[k] = std::max(w[k], width(l[k]));
  std::ostringstream o;
  for (const auto& l : lines) {
    std::string line;
    for (std::size_t k = 0; k < l.size(); ++k) {
      const std::string pad(w[k] - width(l[k]), ' ');
      const bool right = k >= 2 && k <= 6;  // numbers right-aligned
      line += (k ? "  " : "") + (right ? pad + l[k] : l[k] + (k + 1 < l.size() ? pad : ""));
    }
    o << line << "\n";
  }
  for (const auto& n : notes) o << n << "\n";
  return o.str();
}

}  // namespace bench
