#pragma once
// Typed access to a parameter block (a pipeline's `params:` in the config) that rejects unknown
// keys and wrong types with a message naming the key and, when known, the config file and line.
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "src/util/error.h"

namespace bench {

class Params {
 public:
  Params() = default;
  // `where`: e.g. "pipelines[1].params"; `lines`: the line of each key, when known (a nested
  // mapping's keys as "block.key"); `at`: the block's own line, for a key that has none (a
  // required key that is missing).
  Params(nlohmann::json values, std::string where, std::map<std::string, SourceLine> lines = {}, SourceLine at = {});

  bool has(const std::string& key) const { return values_.contains(key); }
  double number(const std::string& key, double fallback);  // finite
  // A whole number within [lo, hi] (by default what an int holds: nothing is truncated).
  long integer(const std::string& key, long fallback, long lo = -2147483647L - 1, long hi = 2147483647L);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  // Text that may also be written as a whole number (a SLURM time of `10` minutes, `mem: 8000`).
  std::string scalarText(const std::string& key, const std::string& fallback);
  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& fallback);  // a list of strings
  std::vector<double> numbers(const std::string& key);                                               // a list of finite numbers
  std::vector<long long> integers(const std::string& key, long long lo, long long hi);               // a list of whole numbers
  // The value as given (null when absent), for an option of its own shape.
  const nlohmann::json& value(const std::string& key);
  // The mapping under `key` as a block of its own ("evaluation.rpe"), with its keys' lines; an
  // empty block when absent.
  Params child(const std::string& key);
  // One of `choices`.
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& choices);
  // Throws when a key was never asked for (a typo, or an option this pipeline does not have).
  void finish() const;
  // Throws "unknown key (known: ...)" for a key not among `known` (before any value is read: a
  // typo is named as such, not as a wrong value).
  void allowKeys(const std::vector<std::string>& known) const;
  // An InputError naming the key: "file:line: where.key: message".
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  // "where.key" ("where" for an empty key).
  std::string path(const std::string& key) const;
  // An options struct's own check failed with `e`: the error names the option an OptionError
  // carries (a table's range check, a rule across options), with its line; any other exception is
  // about a member no config sets, and names the block.
  [[noreturn]] void failCheck(const std::exception& e) const;
  const nlohmann::json& values() const { return values_; }

 private:
  const nlohmann::json* find(const std::string& key);
  nlohmann::json values_ = nlohmann::json::object();
  std::string where_;
  std::map<std::string, SourceLine> lines_;
  SourceLine at_;
  std::set<std::string> used_;
};

}  // namespace bench
