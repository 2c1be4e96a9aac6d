#include "datasets/loaders/number_files.h"

#include <cmath>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

double xmlNumber(const std::string& xml, const std::string& tag, double fallback) {
  // A plain search (std::regex recurses per character and can exhaust the stack on long input).
  const std::string open = "<" + tag + ">", close = "</" + tag + ">";
  const std::size_t a = xml.find(open);
  if (a == std::string::npos) return fallback;
  const std::size_t b = xml.find(close, a + open.size());
  if (b == std::string::npos) return fallback;
  double v;
  if (parseDouble(trim(xml.substr(a + open.size(), b - a - open.size())), v) && std::isfinite(v)) return v;
  return fallback;
}

std::vector<double> readNumbers(const std::string& path, std::size_t count) {
  std::vector<double> v;
  for (const auto& [no, line] : readLines(path, "file", true, false)) {
    if (v.size() == count) break;
    for (const std::string& f : splitFields(line, true)) {
      double x;
      if (!parseDouble(f, x)) throw fileError(path, no, "'" + clip(f) + "' is not a number");
      v.push_back(x);
      if (v.size() == count) break;
    }
  }
  if (v.size() < count) throw fileError(path, 0, "expected " + std::to_string(count) + " numbers, found " + std::to_string(v.size()));
  return v;
}

Pose poseFromRows(const std::vector<double>& v, const std::string& path) {
  Pose p;
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k) p(r, k) = v.at(static_cast<std::size_t>(r * 4 + k));
  if (!p.allFinite()) return p;
  const std::string problem = rotationProblem(p.block<3, 3>(0, 0));
  if (!problem.empty()) throw fileError(path, 0, "pose: " + problem);
  if (std::abs(p(3, 0)) > 1e-9 || std::abs(p(3, 1)) > 1e-9 || std::abs(p(3, 2)) > 1e-9 || std::abs(p(3, 3) - 1.0) > 1e-9)
    throw fileError(path, 0, "pose: the last row of a 4x4 pose must be 0 0 0 1");
  return p;
}

}  // namespace bench
