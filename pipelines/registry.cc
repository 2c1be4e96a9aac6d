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
template <class Options>
std::unique_ptr<Pipeline> create(Params& params) {
  return std::make_unique<PipelineOf<Options>>(Options::parse(params));
}
// The body of every type pipelines/pipeline_types.cc lists (Pipelines.EveryTypeRuns checks the
// two lists agree).
struct PipelineBody {
  const char* name;
  std::unique_ptr<Pipeline> (*create)(Params& params);
};
const PipelineBody kBodies[] = {{"sfm", create<SfmOptions>},          {"rgbd", create<RgbdOptions>},     {"open3d", create<Open3dOptions>},
                                {"tracker", create<TrackerOptions>},  {"colmap", create<ColmapOptions>}, {"vsfm", create<VsfmOptions>},
                                {"external", create<ExternalOptions>}};
}  // namespace

std::unique_ptr<Pipeline> createPipeline(const std::string& type, Params params) {
  for (const PipelineBody& b : kBodies)
    if (type == b.name) {
      std::unique_ptr<Pipeline> p = b.create(params);
      params.finish();
      return p;
    }
  throw Error("unknown pipeline type '" + type + "' (" + knownPipelineTypes() + ")");
}

}  // namespace bench
