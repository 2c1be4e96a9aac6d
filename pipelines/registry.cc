#include "pipelines/registry.h"

#include "pipelines/colmap/colmap_pipeline.h"
#include "pipelines/external/external_pipeline.h"
#include "pipelines/open3d/open3d_pipeline.h"
#include "pipelines/rgbd/rgbd_pipeline.h"
#include "pipelines/sfm/sfm_pipeline.h"
#include "pipelines/tracker/tracker_pipeline.h"
#include "pipelines/vsfm/vsfm_pipeline.h"
#include "src/util/error.h"

namespace bench {

namespace {
// A pipeline type: its name (as pipelines/pipeline_types.cc lists it), how it is made from its
// params, and its options with their defaults.
struct PipelineType {
  const char* name;
  std::unique_ptr<Pipeline> (*create)(Params& params);
  std::vector<OptionInfo> (*options)();
};

template <class Options>
std::unique_ptr<Pipeline> create(Params& params) {
  return std::make_unique<PipelineOf<Options>>(Options::parse(params));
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

const PipelineType kTypes[] = {
    {"colmap", create<ColmapOptions>, optionsOf<ColmapOptions>}, {"sfm", create<SfmOptions>, sfmOptions},
    {"rgbd", create<RgbdOptions>, optionsOf<RgbdOptions>},       {"open3d", create<Open3dOptions>, optionsOf<Open3dOptions>},
    {"tracker", create<TrackerOptions>, trackerOptions},         {"external", create<ExternalOptions>, optionsOf<ExternalOptions>},
    {"vsfm", create<VsfmOptions>, optionsOf<VsfmOptions>}};

const PipelineType& typeNamed(const std::string& type) {
  for (const PipelineType& t : kTypes)
    if (type == t.name) return t;
  throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + ")");
}
}  // namespace

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params) {
  std::unique_ptr<Pipeline> p = typeNamed(type).create(params);
  params.finish();
  return p;
}

std::vector<OptionInfo> pipelineOptions(const std::string& type) { return typeNamed(type).options(); }

}  // namespace bench
