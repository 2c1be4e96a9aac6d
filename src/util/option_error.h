#pragma once
// A value of an options struct that the struct's own check refuses (out of its table's range, not
// among its choices, or against a rule across options), naming the option's key: thrown by
// validate(), so that the reader of a config block (Params::failCheck) gives the key's
// file:line, and nobody searches the message for it. Numerics throw it (src/core), so it needs
// nothing but the standard library.
#include <stdexcept>
#include <string>
#include <utility>

namespace bench {

class OptionError : public std::invalid_argument {
 public:
  OptionError(std::string key, const std::string& what) : std::invalid_argument(what), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

}  // namespace bench
