#pragma once
// The one interface every pipeline implements. A pipeline runs in its own process (see
// src/runner): it reads the dataset, estimates camera poses, and hands back a trajectory, an
// optional map cloud and its per-stage times. The runner writes them to files and evaluates.
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "datasets/dataset.h"
#include "pipelines/pipeline_config.h"
#include "src/io/ply.h"
#include "src/util/option_table.h"

namespace bench {

struct RunContext {
  std::string work_dir;  // the run folder; scratch files may go below work_dir/work
  unsigned seed = 1;     // for RANSAC and the like: every run reproducible from its seed
  int threads = 1;
  std::function<void(std::size_t done, std::size_t total)> progress = [](std::size_t, std::size_t) {};
};

struct PipelineOutput {
  Trajectory trajectory;  // camera-to-world, stamped with the frames' stamps; only estimated frames
  std::optional<PointCloud> cloud;
  std::vector<std::pair<std::string, double>> stages;  // name, seconds
  std::vector<std::string> notes;                      // e.g. which frames failed and why
  nlohmann::json extra = nlohmann::json::object();     // pipeline-specific counters
  void addStage(const std::string& name, double seconds) { stages.emplace_back(name, seconds); }
};

// A pipeline that runs: its config (requirements, tool versions) and its body.
class Pipeline : public PipelineConfig {
 public:
  // Throws on failure (the runner records the run as failed with the message).
  virtual void run(const Dataset& data, const RunContext& ctx, PipelineOutput& out) = 0;
};

// Every pipeline is this class for its options struct. A pipeline's header declares, next to its
// options header, the function its .cc defines for it:
// `void runPipeline(const SfmOptions&, const Dataset&, const RunContext&, PipelineOutput&)`.
template <class Options>
class PipelineOf final : public PipelineConfigOf<Options, Pipeline> {
 public:
  using PipelineConfigOf<Options, Pipeline>::PipelineConfigOf;
  void run(const Dataset& data, const RunContext& ctx, PipelineOutput& out) override { runPipeline(this->o_, data, ctx, out); }
};

// Seconds since an arbitrary start, monotonic.
double monotonicSeconds();

// What an external reconstruction registered, as the output: `registered` (frame index,
// camera-to-world) in frame order as the trajectory, a note for every frame it left out ("frame
// N: not registered by TOOL"). A frame given twice is an error.
void setRegisteredFrames(const Dataset& data, std::vector<std::pair<std::size_t, Pose>> registered, const std::string& tool, PipelineOutput& out);

// A reconstruction's points (anything with `xyz` and `rgb`: COLMAP's, NVM's) as a coloured cloud.
template <class Points>
PointCloud colouredCloud(const Points& points) {
  PointCloud cloud;
  for (const auto& p : points) {
    cloud.points.emplace_back(p.xyz.template cast<float>());
    cloud.colors.push_back(p.rgb);
  }
  return cloud;
}

}  // namespace bench
