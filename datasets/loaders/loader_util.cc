#include <regex>
#include "datasets/loaders/loader_util.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

double xmlNumber(const std::string& xml, const std::string& tag, double fallback) {
  const std::regex re("<" + tag + ">\\s*([-+0-9.eE]+)\\s*</" + tag + ">");
  std::smatch m;
  double v;
  if (std::regex_search(xml, m, re) && parseDouble(m[1], v) && std::isfinite(v)) return v;
  return fallback;
}

void imageSize(const std::string& path, int& width, int& height) {
  const cv::Mat m = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (m.empty()) throw fileError(path, 0, "missing or unreadable image");
  width = m.cols;
  height = m.rows;
}

void fillImageSize(Dataset& d) {
  if (d.K.width > 0 && d.K.height > 0) return;
  if (d.frames.empty()) return;
  imageSize(d.frames.front().image, d.K.width, d.K.height);
}

std::vector<std::string> listFiles(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && endsWith(e.path().filename().string(), suffix)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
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

void sortFramesById(Dataset& d) {
  std::stable_sort(d.frames.begin(), d.frames.end(), [](const Frame& a, const Frame& b) { return a.id < b.id; });
}

std::vector<double> readNumbers(const std::string& path, std::size_t count) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open file");
  std::vector<double> v;
  std::string line;
  long no = 0;
  while (std::getline(in, line) && v.size() < count) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    for (const std::string& f : splitFields(line, true)) {
      double x;
      if (!parseDouble(f, x)) throw fileError(path, no, "'" + clip(f) + "' is not a number");
      v.push_back(x);
      if (v.size() == count) break;
    }
  }
  if (v.size() < count)
    throw fileError(path, 0, "expected " + std::to_string(count) + " numbers, found " + std::to_string(v.size()));
  return v;
}

}  // namespace bench
