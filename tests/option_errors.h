#pragma once
// What an options struct's validate() says of itself: the key and the message of its OptionError
// (src/util/option_table.h), both "" when it passes.
#include <string>
#include <utility>

#include "src/util/option_table.h"

namespace bench {

template <class T>
std::pair<std::string, std::string> optionError(const T& options) {
  try {
    options.validate();
  } catch (const OptionError& e) {
    return {e.key(), e.what()};
  }
  return {"", ""};
}

}  // namespace bench
