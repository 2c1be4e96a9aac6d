#pragma once
// Errors that name where the bad input is: a file, a line, a config key.
#include <stdexcept>
#include <string>

namespace bench {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

// "file:line: message" (line omitted when <= 0).
Error fileError(const std::string& file, long line, const std::string& message);

}  // namespace bench
