#include "pipelines/pipeline_types.h"

#include "pipelines/colmap/colmap_options.h"
#include "pipelines/external/external_options.h"
#include "pipelines/open3d/open3d_options.h"
#include "pipelines/rgbd/rgbd_options.h"
#include "pipelines/sfm/sfm_options.h"
#include "pipelines/tracker/tracker_options.h"
#include "pipelines/vsfm/vsfm_options.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {

namespace {
// A pipeline type: its name, how its params are checked, and its options with their defaults.
// pipelines/registry.cc makes the pipeline of each (Pipelines.EveryTypeRuns checks the two agree).
struct PipelineType {
  const char* name;
  std::unique_ptr<PipelineConfig> (*check)(Params& params);
  std::vector<OptionInfo> (*options)();
};

template <class Options>
std::unique_ptr<PipelineConfig> check(Params& params) {
  return std::make_unique<PipelineConfigOf<Options>>(Options::parse(params));
}
template <class Options>
std::vector<OptionInfo> optionsOf() {
  return Options::table().describe(Options());
}
std::vector<OptionInfo> sfmOptions() { return SfmOptions::table().describe(SfmOptions::defaults()); }
// The tracker's own options, then the odometry's (the rgbd pipeline's).
std::vector<OptionInfo> trackerOptions() {
  std::vector<OptionInfo> o = optionsOf<TrackerOptions>();
  const std::vector<OptionInfo> vo = optionsOf<RgbdOptions>();
  o.insert(o.end(), vo.begin(), vo.end());
  return o;
}

// Every pipeline type, once, in the order `bench params` lists them.
const PipelineType kTypes[] = {{"sfm", check<SfmOptions>, sfmOptions},
                               {"rgbd", check<RgbdOptions>, optionsOf<RgbdOptions>},
                               {"open3d", check<Open3dOptions>, optionsOf<Open3dOptions>},
                               {"tracker", check<TrackerOptions>, trackerOptions},
                               {"colmap", check<ColmapOptions>, optionsOf<ColmapOptions>},
                               {"vsfm", check<VsfmOptions>, optionsOf<VsfmOptions>},
                               {"external", check<ExternalOptions>, optionsOf<ExternalOptions>}};

const PipelineType* find(const std::string& type) {
  for (const PipelineType& t : kTypes)
    if (type == t.name) return &t;
  return nullptr;
}
const PipelineType& typeNamed(const std::string& type) {
  if (const PipelineType* t = find(type)) return *t;
  throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + ")");
}
}  // namespace

bool isKnownPipelineType(const std::string& t) { return find(t) != nullptr; }
std::string knownPipelineTypes() { return joinNames(pipelineTypes()); }
std::vector<std::string> pipelineTypes() {
  std::vector<std::string> out;
  for (const PipelineType& t : kTypes) out.push_back(t.name);
  return out;
}

std::unique_ptr<PipelineConfig> checkPipeline(const std::string& type, Params params) {
  std::unique_ptr<PipelineConfig> p = typeNamed(type).check(params);
  params.finish();
  return p;
}

std::vector<OptionInfo> pipelineOptions(const std::string& type) { return typeNamed(type).options(); }

}  // namespace bench
