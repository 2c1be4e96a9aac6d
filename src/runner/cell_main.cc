#include "src/runner/cell_main.h"

#include <opencv2/core.hpp>

#include <cstdio>
#include <filesystem>

#include "datasets/loaders/registry.h"
#include "pipelines/registry.h"
#include "src/io/json_file.h"
#include "src/io/trajectory_io.h"
#include "src/runner/cell_spec.h"
#include "src/runner/supervise.h"
#include "src/util/allocator.h"
#include "src/util/error.h"

namespace bench {
namespace fs = std::filesystem;

namespace {
// The child side's work, in the supervised worker process.
int cellWork(const std::string& spec_path) {
  try {
    const CellSpec spec = CellSpec::fromJson(readJsonFile(spec_path));
    const fs::path dir = fs::path(spec_path).parent_path();
    cv::setNumThreads(spec.threads);  // OpenCV's own thread pool keeps to the run's share as well
    if (!keepFreedMemory())
      std::fprintf(stderr, "warning: glibc refused the allocator's settings (src/util/allocator.h): the run is slower, its figures the same\n");
    const Dataset data = loadDataset(spec.dataset);
    std::unique_ptr<Pipeline> p = createPipeline(spec.pipeline.type, Params(spec.pipeline.params, "pipeline.params"));
    const std::string unmet = p->unmetRequirement(data);
    if (!unmet.empty()) throw Error(unmet);
    RunContext ctx;
    ctx.work_dir = dir.string();
    ctx.seed = spec.seed;
    ctx.threads = spec.threads;
    ctx.progress = [](std::size_t done, std::size_t total) {
      std::fprintf(stderr, "@progress %zu %zu\n", done, total);
      std::fflush(stderr);
    };
    PipelineOutput out;
    const double t0 = monotonicSeconds();
    p->run(data, ctx, out);  // an external pipeline does not come back
    const double total = monotonicSeconds() - t0;
    if (out.trajectory.empty()) throw Error("the pipeline estimated no pose");
    writeTum((dir / "trajectory.txt").string(), out.trajectory);
    if (out.cloud && out.cloud->size() > 0) writePly((dir / "cloud.ply").string(), *out.cloud);
    nlohmann::json stages = nlohmann::json::object();
    for (const auto& [name, s] : out.stages) stages[name] = s;
    const nlohmann::json info = {{"stages_s", stages},
                                 {"pipeline_s", total},
                                 {"frames", data.frames.size()},
                                 {"estimated", out.trajectory.size()},
                                 {"fps", total > 0 ? static_cast<double>(data.frames.size()) / total : 0.0},
                                 {"notes", out.notes},
                                 {"extra", out.extra},
                                 {"tool_versions", p->toolVersions()}};
    writeJsonFile((dir / "pipeline.json").string(), info, 2);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
}  // namespace

int cellMain(const std::string& spec_path) {
  superviseTree([&] { return cellWork(spec_path); });
}

}  // namespace bench
