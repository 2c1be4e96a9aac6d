#pragma once
// COLMAP driven through its command line (Debian package `colmap`, CPU, headless): feature
// extraction with the dataset's known intrinsics, exhaustive or sequential matching, mapper,
// model conversion; registered images are mapped back to frames.
#include <map>
#include <string>
#include <vector>

#include "pipelines/pipeline.h"
#include "pipelines/colmap/colmap_options.h"

namespace bench {

void runPipeline(const ColmapOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out);

// A COLMAP workspace in ctx.work_dir/work/colmap: the frames as images COLMAP reads (named by
// position: 000000.png, ...), its database and log files. Stage "prepare". Throws bench::Error
// when `binary` is not installed.
struct ColmapWorkspace {
  std::string binary, work, images, database, log;  // the program; folders and files
  std::map<std::string, std::size_t> frame_of;      // image name -> frame index
};
ColmapWorkspace prepareColmapWorkspace(const Dataset& data, const RunContext& ctx, const std::string& binary, PipelineOutput& out);
// COLMAP's front end: its feature_extractor given the dataset's K (one PINHOLE camera; stage
// "extraction"), then its exhaustive or sequential matcher, which verifies each pair's geometry
// (stage "matching").
void runColmapExtraction(const ColmapWorkspace& ws, const Dataset& data, const RunContext& ctx, const ColmapOptions& o, PipelineOutput& out);
void runColmapMatching(const ColmapWorkspace& ws, const Dataset& data, const RunContext& ctx, const ColmapOptions& o, PipelineOutput& out);
// COLMAP's incremental mapper on the workspace's database (stage "mapping"), intrinsics held
// unless refine_intrinsics.
void runColmapMapper(const ColmapWorkspace& ws, const RunContext& ctx, bool refine_intrinsics, int min_model_size, PipelineOutput& out);
// The mapper's largest model as the output: trajectory (unregistered frames noted), cloud,
// extra models / registered_images / points3d / observations. Stage "convert".
void setLargestColmapModel(const ColmapWorkspace& ws, const Dataset& data, PipelineOutput& out);
// One more COLMAP step (argv[0] the binary, argv[1] the command) logged to ws.log, timed as
// `stage`; throws with the end of the log when it fails.
void runColmapStep(const ColmapWorkspace& ws, const std::string& stage, const std::vector<std::string>& argv, PipelineOutput& out);

}  // namespace bench
