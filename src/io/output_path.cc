#include "src/io/output_path.h"

#include <algorithm>
#include <filesystem>

#include "src/util/error.h"

namespace bench {
namespace fs = std::filesystem;

void refuseOverwritingInputs(const std::string& out, const std::vector<std::string>& inputs, const std::string& what) {
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(out, ec);
  for (const std::string& in : inputs) {
    if (in.empty()) continue;
    std::error_code e1, e2;
    const bool same = (fs::exists(out, e1) && fs::exists(in, e2) && fs::equivalent(out, in, ec)) || (!o.empty() && fs::weakly_canonical(in, e1) == o);
    if (same) throw Error(what + ": the output " + out + " is the input " + in + " (refusing to overwrite it)");
  }
}

void refuseInside(const std::string& out, const std::string& dir, const std::string& message) {
  std::error_code ec;
  const fs::path o = fs::weakly_canonical(out, ec), d = fs::weakly_canonical(dir, ec);
  if (o.empty() || d.empty()) return;
  const auto mismatch = std::mismatch(d.begin(), d.end(), o.begin(), o.end());
  if (mismatch.first == d.end()) throw Error(message + " (" + out + " is inside " + dir + ")");
}

}  // namespace bench
