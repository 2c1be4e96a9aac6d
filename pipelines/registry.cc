#include "pipelines/registry.h"

#include "pipelines/colmap/colmap_pipeline.h"
#include "pipelines/external/external_pipeline.h"
#include "pipelines/rgbd/rgbd_pipeline.h"
#include "pipelines/sfm/sfm_pipeline.h"
#include "pipelines/tracker/tracker_pipeline.h"
#include "pipelines/vsfm/vsfm_pipeline.h"
#include "src/util/error.h"

namespace bench {

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params) {
  std::unique_ptr<Pipeline> p;
  if (type == "colmap")
    p = std::make_unique<PipelineOf<ColmapOptions>>(ColmapOptions::parse(params));
  else if (type == "sfm")
    p = std::make_unique<PipelineOf<SfmOptions>>(SfmOptions::parse(params));
  else if (type == "rgbd")
    p = std::make_unique<PipelineOf<RgbdOptions>>(RgbdOptions::parse(params));
  else if (type == "tracker")
    p = std::make_unique<PipelineOf<TrackerOptions>>(TrackerOptions::parse(params));
  else if (type == "external")
    p = std::make_unique<PipelineOf<ExternalOptions>>(ExternalOptions::parse(params));
  else if (type == "vsfm")
    p = std::make_unique<PipelineOf<VsfmOptions>>(VsfmOptions::parse(params));
  else
    throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + ")");
  params.finish();
  return p;
}

std::vector<OptionInfo> pipelineOptions(const std::string& type) {
  if (type == "colmap") return ColmapOptions::table().describe(ColmapOptions());
  if (type == "sfm") return SfmOptions::table().describe(SfmOptions::defaults());
  if (type == "rgbd") return RgbdOptions::table().describe(RgbdOptions());
  if (type == "tracker") {  // its own options, then the odometry's (the rgbd pipeline's)
    std::vector<OptionInfo> o = TrackerOptions::table().describe(TrackerOptions());
    const std::vector<OptionInfo> vo = RgbdOptions::table().describe(RgbdOptions());
    o.insert(o.end(), vo.begin(), vo.end());
    return o;
  }
  if (type == "external") return ExternalOptions::table().describe(ExternalOptions());
  if (type == "vsfm") return VsfmOptions::table().describe(VsfmOptions());
  throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + ")");
}

}  // namespace bench
