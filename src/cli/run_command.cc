#include "src/cli/run_command.h"

#include <cstdio>
#include <exception>
#include <new>
#include <stdexcept>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

int runCommand(const char* cmd, CommandFunction fn, int argc, char** argv) {
  try {
    return fn(argc, argv);
  } catch (const Error& e) {
    std::fprintf(stderr, "bench %s: error: %s\n", cmd, clip(e.what(), 4000).c_str());
  } catch (const std::bad_alloc&) {
    // A library's own words ("std::bad_alloc", "vector::_M_default_append") never reach the user.
    std::fprintf(stderr, "bench %s: error: out of memory (an input larger than this machine can hold, or a corrupt size in one)\n", cmd);
  } catch (const std::length_error&) {
    std::fprintf(stderr, "bench %s: error: an input declares a size too large to hold (corrupt file?)\n", cmd);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench %s: error: %s\n", cmd, clip(e.what(), 4000).c_str());
  }
  return 2;
}

}  // namespace bench
