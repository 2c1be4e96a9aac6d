#pragma once
// A config's pipeline block once checked: its options as the type's table parsed them, what it
// needs of a dataset and the versions of the tools it drives. Light (no OpenCV, Ceres, PCL,
// ViSP): config checks and planning (`bench run --dry-run`) need this of a pipeline, not the
// pipeline itself (pipelines/pipeline.h, which runs in a cell's process).
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

#include "datasets/dataset.h"
#include "src/util/option_table.h"

namespace bench {

class PipelineConfig {
 public:
  virtual ~PipelineConfig() = default;
  // What `data` lacks for this pipeline (depth, one camera for all images, a model, enough
  // frames), or "" when nothing is missing. Checked for every (dataset, pipeline) pair before a
  // matrix starts any run (a config error), and by each run before it starts. A program missing
  // on this machine is not a requirement of the data: its runs fail with the reason.
  virtual std::string unmetRequirement(const Dataset& data) const = 0;
  // Versions of external tools it drives, for the run record (e.g. {"colmap": "3.8"}).
  virtual nlohmann::json toolVersions() const = 0;
};

// A pipeline's defaults: no requirement of the data, no external tool.
template <class Options>
std::string unmetRequirementOf(const Options&, const Dataset&) {
  return "";
}
template <class Options>
nlohmann::json toolVersionsOf(const Options&) {
  return nlohmann::json::object();
}

// Every pipeline's config is this class for its options struct (parsed by the struct's table).
// A pipeline's options header (pipelines/<type>/<type>_options.h) declares, next to the struct,
// `unmetRequirementOf(const SfmOptions&, const Dataset&)` and `toolVersionsOf(const SfmOptions&)`
// when it has requirements or drives an external tool (the templates above otherwise).
// (`Base`: PipelineConfig, or Pipeline for PipelineOf, which adds the body.)
template <class Options, class Base = PipelineConfig>
class PipelineConfigOf : public Base {
 public:
  explicit PipelineConfigOf(Options o) : o_(std::move(o)) {}
  std::string unmetRequirement(const Dataset& data) const override { return unmetRequirementOf(o_, data); }
  nlohmann::json toolVersions() const override { return toolVersionsOf(o_); }

 protected:
  Options o_;
};

}  // namespace bench
