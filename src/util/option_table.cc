#include "src/util/option_table.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace bench {

std::string optionNumberText(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::floor(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

std::string optionRangeText(double lo, double hi, bool lo_open, bool whole) {
  const double big = whole ? 2147483647.0 : std::numeric_limits<double>::max();
  const bool no_lo = whole ? lo <= -2147483648.0 : lo <= -big, no_hi = hi >= big || (whole && hi >= 4294967295.0);
  if (no_lo && no_hi) return "";
  if (no_hi) return std::string(lo_open ? "> " : ">= ") + optionNumberText(lo);
  if (no_lo) return "<= " + optionNumberText(hi);
  if (lo_open) return "> " + optionNumberText(lo) + ", <= " + optionNumberText(hi);
  return optionNumberText(lo) + " .. " + optionNumberText(hi);
}

std::string optionRangePhrase(double lo, double hi, bool lo_open) {
  const double big = 2147483647.0;
  const bool no_lo = lo <= -big, no_hi = hi >= big;
  if (no_hi) return (lo_open ? "above " : "at least ") + optionNumberText(lo);
  if (no_lo) return "at most " + optionNumberText(hi);
  if (lo_open) return "above " + optionNumberText(lo) + " and at most " + optionNumberText(hi);
  return "between " + optionNumberText(lo) + " and " + optionNumberText(hi);
}

std::string optionsMarkdown(const std::vector<OptionInfo>& options) {
  std::string s = "| option | type | default | range | unit | what it does |\n|---|---|---|---|---|---|\n";
  auto cell = [](std::string t) {
    std::string o;
    for (const char c : t) o += c == '|' ? std::string("\\|") : std::string(1, c);
    return o;
  };
  for (const OptionInfo& o : options)
    s += "| `" + o.key + "` | " + o.type + " | `" + cell(o.default_value) + "` | " + cell(o.range) + " | " + o.unit + " | " + cell(o.doc) + " |\n";
  return s;
}

std::string optionsText(const std::vector<OptionInfo>& options) {
  std::size_t wk = 0, wd = 0;
  for (const OptionInfo& o : options) {
    wk = std::max(wk, o.key.size());
    wd = std::max(wd, o.default_value.size());
  }
  std::string s;
  for (const OptionInfo& o : options) {
    std::string line = "  " + o.key + std::string(wk - o.key.size() + 2, ' ') + o.default_value + std::string(wd - o.default_value.size() + 2, ' ');
    std::string what = o.doc;
    if (!o.range.empty() || !o.unit.empty()) what += " [" + o.range + (o.range.empty() || o.unit.empty() ? "" : "; ") + o.unit + "]";
    s += line + what + "\n";
  }
  return s;
}

}  // namespace bench
