#include "pipelines/pipeline.h"

#include <algorithm>
#include <chrono>

#include "src/util/error.h"

namespace bench {

double monotonicSeconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

void setRegisteredFrames(const Dataset& data, std::vector<std::pair<std::size_t, Pose>> registered, const std::string& tool, PipelineOutput& out) {
  std::sort(registered.begin(), registered.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<char> seen(data.frames.size(), 0);
  for (const auto& [i, p] : registered) {
    if (seen.at(i)) throw Error(tool + " registered frame " + std::to_string(data.frames[i].id) + " twice");
    seen[i] = 1;
    out.trajectory.push(data.frames[i].stamp, p);
  }
  for (std::size_t i = 0; i < data.frames.size(); ++i)
    if (!seen[i]) out.notes.push_back("frame " + std::to_string(data.frames[i].id) + ": not registered by " + tool);
}

}  // namespace bench
