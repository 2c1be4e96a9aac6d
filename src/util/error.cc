#include "src/util/error.h"

namespace bench {

Error fileError(const std::string& file, long line, const std::string& message) {
  if (line > 0) return Error(file + ":" + std::to_string(line) + ": " + message);
  return Error(file + ": " + message);
}

}  // namespace bench
