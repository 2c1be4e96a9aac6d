#pragma once
// Typed access to a parameter block (a pipeline's `params:` in the config) that rejects unknown
// keys and wrong types with a message naming the key and, when known, the config file and line.
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace bench {

class Params {
 public:
  Params() = default;
  // `where`: e.g. "pipelines[1].params"; `lines`: key -> "file:line" of each key, when known.
  Params(nlohmann::json values, std::string where, std::map<std::string, std::string> lines = {});

  bool has(const std::string& key) const { return values_.contains(key); }
  double number(const std::string& key, double fallback);  // finite
  // A whole number within [lo, hi] (by default what an int holds: nothing is truncated).
  long integer(const std::string& key, long fallback, long lo = -2147483647L - 1, long hi = 2147483647L);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  // Text that may also be written as a whole number (a SLURM time of `10` minutes, `mem: 8000`).
  std::string scalarText(const std::string& key, const std::string& fallback);
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback);  // a list of strings
  // One of `choices`.
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
  // Throws when a key was never asked for (a typo, or an option this pipeline does not have).
  void finish() const;
  // An error naming the key: "file:line: where.key: message".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // An options struct's own check failed with `e`: the error names the option an OptionError
  // carries (a table's range check, a rule across options), with its line; any other exception is
  // about a member no config sets, and names the block.
  [[noreturn]] void failCheck(const std::exception& e) const;
  const nlohmann::json& values() const { return values_; }

 private:
  const nlohmann::json* find(const std::string& key);
  nlohmann::json values_ = nlohmann::json::object();
  std::string where_;
  std::map<std::string, std::string> lines_;
  std::set<std::string> used_;
};

}  // namespace bench
