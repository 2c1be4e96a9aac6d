#pragma once
// Minimal command-line parsing for the subcommands: --key value, --flag, positionals.
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

// True when any argument after the subcommand is --help.
inline bool wantsHelp(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--help") return true;
  return false;
}

class Args {
 public:
  // `flags`: options without a value; `options`: options taking a value.
  Args(int argc, char** argv, int first, const std::set<std::string>& flags, const std::set<std::string>& options) {
    for (int i = first; i < argc; ++i) {
      const std::string a = argv[i];
      if (startsWith(a, "--")) {
        const std::string k = a.substr(2);
        if (flags.count(k)) {
          flags_.insert(k);
        } else if (options.count(k)) {
          if (i + 1 >= argc) throw Error("option --" + k + " needs a value");
          values_[k] = argv[++i];
        } else {
          throw Error("unknown option " + a);
        }
      } else {
        positional_.push_back(a);
      }
    }
  }
  bool flag(const std::string& k) const { return flags_.count(k) > 0; }
  bool has(const std::string& k) const { return values_.count(k) > 0; }
  std::string text(const std::string& k, const std::string& fallback) const {
    auto it = values_.find(k);
    return it == values_.end() ? fallback : it->second;
  }
  double number(const std::string& k, double fallback) const {
    auto it = values_.find(k);
    if (it == values_.end()) return fallback;
    double v;
    if (!parseDouble(it->second, v) || !std::isfinite(v)) throw Error("--" + k + " takes a finite number, not '" + clip(it->second) + "'");
    return v;
  }
  // A whole number in [lo, hi]: "3.7", "1e30" or "-1" where 0 is the least are errors naming --k.
  long long integer(const std::string& k, long long fallback, long long lo, long long hi) const {
    auto it = values_.find(k);
    if (it == values_.end()) return fallback;
    long long v;
    if (!parseLong(it->second, v)) throw Error("--" + k + " takes a whole number, not '" + clip(it->second) + "'");
    if (v < lo || v > hi) throw Error("--" + k + " must be between " + std::to_string(lo) + " and " + std::to_string(hi) + ", not " + it->second);
    return v;
  }
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::set<std::string> flags_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace bench
