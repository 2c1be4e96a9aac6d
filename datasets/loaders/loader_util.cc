#include "datasets/loaders/loader_util.h"

#include <algorithm>
#include <filesystem>
#include <cmath>
#include <fstream>

#include "src/io/image_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

void fillImageSize(Dataset& d) {
  if (d.K.width > 0 && d.K.height > 0) return;
  if (d.frames.empty()) return;
  imageFileSize(d.frames.front().image, d.K.width, d.K.height);
}

std::vector<std::string> listFiles(const std::string& dir, const std::string& suffix) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && endsWith(e.path().filename().string(), suffix)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

void sortFramesById(Dataset& d) {
  std::stable_sort(d.frames.begin(), d.frames.end(), [](const Frame& a, const Frame& b) { return a.id < b.id; });
}

}  // namespace bench
