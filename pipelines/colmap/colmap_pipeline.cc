#include "pipelines/colmap/colmap_pipeline.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <regex>

#include "datasets/images.h"
#include "src/io/colmap_model.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

std::string frameName(std::size_t i, const std::string& ext) {
  char b[32];
  std::snprintf(b, sizeof b, "%06zu", i);
  return b + ext;
}

}  // namespace

ColmapWorkspace prepareColmapWorkspace(const Dataset& data, const RunContext& ctx, const std::string& binary, PipelineOutput& out) {
  if (!programAvailable(binary))
    throw Error("COLMAP is not installed: '" + binary + "' is not on PATH (Debian package 'colmap'; scripts/install-deps.sh installs it)");
  ::setenv("QT_QPA_PLATFORM", "offscreen", 1);
  ColmapWorkspace ws;
  ws.binary = binary;
  ws.work = (fs::path(ctx.work_dir) / "work" / "colmap").string();
  fs::remove_all(ws.work);
  // COLMAP's glog (and Ceres's, inside it) writes log files of its own, by default into $TMPDIR
  // or /tmp, outside the results: into the work folder instead, beside colmap.log.
  ::setenv("GLOG_log_dir", ws.work.c_str(), 1);
  const fs::path images = fs::path(ws.work) / "images";
  ws.images = images.string();
  fs::create_directories(images);
  ws.log = (fs::path(ws.work) / "colmap.log").string();
  ws.database = (fs::path(ws.work) / "database.db").string();

  // Frames as images COLMAP can read, named by position; resized or undistorted copies when the
  // dataset is resized or its lens distorts (COLMAP is given the pinhole K).
  double t0 = monotonicSeconds();
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    const fs::path src(data.frames[i].image);
    std::string ext = src.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    const bool readable = ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".pgm" || ext == ".ppm";
    std::string name;
    if (readable && !data.filesNeedConversion()) {
      name = frameName(i, ext);
      fs::create_symlink(fs::absolute(src), images / name);
    } else {
      name = frameName(i, ".png");
      if (!cv::imwrite((images / name).string(), loadImage(data, i))) throw Error("cannot write " + (images / name).string());
    }
    ws.frame_of[name] = i;
  }
  out.addStage("prepare", monotonicSeconds() - t0);
  return ws;
}

void runColmapExtraction(const ColmapWorkspace& ws, const Dataset& data, const RunContext& ctx, const ColmapOptions& o, PipelineOutput& out) {
  const std::string threads = std::to_string(std::max(1, ctx.threads));
  const std::string seed = std::to_string(ctx.seed);
  char params[256];
  // COLMAP puts the centre of the first pixel at (0.5, 0.5); the harness (like OpenCV) at (0, 0).
  std::snprintf(params, sizeof params, "%.10g,%.10g,%.10g,%.10g", data.K.fx, data.K.fy, data.K.cx + 0.5, data.K.cy + 0.5);
  runColmapStep(ws, "extraction",
                {ws.binary,
                 "feature_extractor",
                 "--database_path",
                 ws.database,
                 "--image_path",
                 ws.images,
                 "--ImageReader.camera_model",
                 "PINHOLE",
                 "--ImageReader.single_camera",
                 "1",
                 "--ImageReader.camera_params",
                 params,
                 "--SiftExtraction.use_gpu",
                 "0",
                 "--SiftExtraction.num_threads",
                 threads,
                 "--SiftExtraction.max_image_size",
                 std::to_string(o.max_image_size),
                 "--SiftExtraction.max_num_features",
                 std::to_string(o.max_features),
                 "--random_seed",
                 seed},
                out);
  ctx.progress(data.frames.size() / 3, data.frames.size());
}

void runColmapMatching(const ColmapWorkspace& ws, const Dataset& data, const RunContext& ctx, const ColmapOptions& o, PipelineOutput& out) {
  const std::string threads = std::to_string(std::max(1, ctx.threads));
  const std::string seed = std::to_string(ctx.seed);
  if (o.matching == "exhaustive") {
    runColmapStep(ws, "matching",
                  {ws.binary, "exhaustive_matcher", "--database_path", ws.database, "--SiftMatching.use_gpu", "0", "--SiftMatching.num_threads",
                   threads, "--random_seed", seed},
                  out);
  } else {
    runColmapStep(ws, "matching",
                  {ws.binary, "sequential_matcher", "--database_path", ws.database, "--SiftMatching.use_gpu", "0", "--SiftMatching.num_threads",
                   threads, "--SequentialMatching.overlap", std::to_string(o.overlap), "--SequentialMatching.quadratic_overlap",
                   o.quadratic_overlap ? "1" : "0", "--SequentialMatching.loop_detection", "0", "--random_seed", seed},
                  out);
  }
  ctx.progress(2 * data.frames.size() / 3, data.frames.size());
}

void runColmapStep(const ColmapWorkspace& ws, const std::string& stage, const std::vector<std::string>& argv, PipelineOutput& out) {
  const double s = monotonicSeconds();
  const int rc = runCommand(argv, ws.log);
  out.addStage(stage, monotonicSeconds() - s);
  if (rc != 0) throw Error("colmap " + argv[1] + " failed with exit code " + std::to_string(rc) + "; its log ends:\n" + tailOfFile(ws.log, 15));
}

void runColmapMapper(const ColmapWorkspace& ws, const RunContext& ctx, bool refine_intrinsics, int min_model_size, PipelineOutput& out) {
  const fs::path sparse = fs::path(ws.work) / "sparse";
  fs::create_directories(sparse);
  const std::string refine = refine_intrinsics ? "1" : "0";
  runColmapStep(ws, "mapping",
                {ws.binary,
                 "mapper",
                 "--database_path",
                 ws.database,
                 "--image_path",
                 ws.images,
                 "--output_path",
                 sparse.string(),
                 "--Mapper.num_threads",
                 std::to_string(std::max(1, ctx.threads)),
                 "--Mapper.ba_refine_focal_length",
                 refine,
                 "--Mapper.ba_refine_principal_point",
                 refine,
                 "--Mapper.ba_refine_extra_params",
                 refine,
                 "--Mapper.min_model_size",
                 std::to_string(min_model_size),
                 "--random_seed",
                 std::to_string(ctx.seed)},
                out);
}

void setLargestColmapModel(const ColmapWorkspace& ws, const Dataset& data, PipelineOutput& out) {
  // COLMAP numbers its models 0, 1, ...
  const double t0 = monotonicSeconds();
  ColmapModel best;
  int models = 0;
  for (const auto& e : fs::directory_iterator(fs::path(ws.work) / "sparse")) {
    if (!e.is_directory()) continue;
    const fs::path txt = fs::path(ws.work) / ("model_txt_" + e.path().filename().string());
    fs::create_directories(txt);
    const int rc =
        runCommand({ws.binary, "model_converter", "--input_path", e.path().string(), "--output_path", txt.string(), "--output_type", "TXT"}, ws.log);
    if (rc != 0) throw Error("colmap model_converter failed; its log ends:\n" + tailOfFile(ws.log, 10));
    ColmapModel m = readColmapModel(txt.string());
    ++models;
    if (m.images.size() > best.images.size()) best = std::move(m);
  }
  if (best.images.empty()) throw Error("COLMAP registered no images (no model was reconstructed); its log ends:\n" + tailOfFile(ws.log, 15));
  std::vector<std::pair<std::size_t, Pose>> reg;
  for (const ColmapImage& im : best.images) {
    const auto it = ws.frame_of.find(im.name);
    if (it != ws.frame_of.end()) reg.emplace_back(it->second, inverseRigid(im.cam_from_world));
  }
  setRegisteredFrames(data, std::move(reg), "COLMAP", out);
  out.cloud = colouredCloud(best.points);
  out.extra["models"] = models;
  out.extra["registered_images"] = best.images.size();
  out.extra["points3d"] = best.points.size();
  std::size_t observations = 0;
  for (const ColmapPoint& p : best.points) observations += p.track.size();
  out.extra["observations"] = observations;
  out.addStage("convert", monotonicSeconds() - t0);
  if (!std::getenv("BENCH_KEEP_WORK")) fs::remove_all(ws.images);
}

void runPipeline(const ColmapOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  const ColmapWorkspace ws = prepareColmapWorkspace(data, ctx, opts.binary, out);
  runColmapExtraction(ws, data, ctx, opts, out);
  runColmapMatching(ws, data, ctx, opts, out);
  runColmapMapper(ws, ctx, opts.refine_intrinsics, opts.min_model_size, out);
  setLargestColmapModel(ws, data, out);
  ctx.progress(data.frames.size(), data.frames.size());
}

}  // namespace bench
