#include "pipelines/vsfm/vsfm_pipeline.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "datasets/images.h"
#include "src/io/atomic_file.h"
#include "src/io/nvm.h"
#include "src/util/error.h"
#include "src/util/subprocess.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

void runPipeline(const VsfmOptions& opts, const Dataset& data, const RunContext& ctx, PipelineOutput& out) {
  // A program missing on this machine fails the run with the reason (the matrix goes on).
  const std::string exe = findExecutable(opts.binary);
  if (exe.empty())
    throw Error("VisualSFM not found ('" + opts.binary +
                "' is not an executable path nor on PATH). It is not a Debian package: "
                "get it from http://ccwu.me/vsfm/ (build it with SiftGPU and PBA as its instructions say), then put VisualSFM on "
                "PATH or give the pipeline 'binary: /path/to/VisualSFM'");
  const fs::path work = fs::path(ctx.work_dir) / "work" / "vsfm";
  fs::remove_all(work);
  const fs::path images = work / "images";
  fs::create_directories(images);
  // Frames as files named by position (converted copies when the files are not what K says).
  std::map<std::string, std::size_t> frame_of;
  std::string list;
  for (std::size_t i = 0; i < data.frames.size(); ++i) {
    char name[32];
    const std::string ext = fs::path(data.frames[i].image).extension().string();
    const bool copy = data.filesNeedConversion() || (ext != ".jpg" && ext != ".png" && ext != ".pgm");
    std::snprintf(name, sizeof name, "%06zu%s", i, copy ? ".png" : ext.c_str());
    const fs::path dst = images / name;
    if (copy) {
      if (!cv::imwrite(dst.string(), loadImage(data, i))) throw Error("cannot write " + dst.string());
    } else {
      fs::create_symlink(fs::absolute(data.frames[i].image), dst);
    }
    frame_of[name] = i;
    list += dst.string() + "\n";
  }
  writeFileAtomic((work / "images.txt").string(), list);
  std::string mode = "sfm";
  if (opts.calibration == "shared") mode += "+shared";
  if (opts.calibration == "fixed") {
    // The principal point from the corner of the first pixel, as COLMAP takes it: an assumption
    // for VisualSFM, whose documentation does not say (README, "vsfm").
    char k[160];
    std::snprintf(k, sizeof k, "+k=%.10g,%.10g,%.10g,%.10g", data.K.fx, data.K.cx + 0.5, data.K.fy, data.K.cy + 0.5);
    mode += k;
  }
  const std::string nvm = (work / "model.nvm").string(), log = (work / "vsfm.log").string();
  std::vector<std::string> argv = {exe, mode, (work / "images.txt").string(), nvm};
  const std::vector<std::string> extra = splitFields(opts.extra_args);
  argv.insert(argv.end(), extra.begin(), extra.end());
  ctx.progress(0, data.frames.size());
  const double t0 = monotonicSeconds();
  const int rc = runCommand(argv, log);
  out.addStage("visualsfm", monotonicSeconds() - t0);
  if (rc != 0) throw Error("VisualSFM failed with exit code " + std::to_string(rc) + "; its log ends:\n" + tailOfFile(log, 15));
  if (!fs::exists(nvm)) throw Error("VisualSFM wrote no model (" + nvm + "); its log ends:\n" + tailOfFile(log, 15));
  const NvmFile f = readNvm(nvm);
  const NvmModel& m = f.largest();
  std::vector<std::pair<std::size_t, Pose>> reg;
  for (const NvmCamera& c : m.cameras) {
    const auto it = frame_of.find(fs::path(c.name).filename().string());
    if (it == frame_of.end()) throw fileError(nvm, c.line, "camera '" + clip(c.name) + "' is none of the images VisualSFM was given");
    reg.emplace_back(it->second, c.worldFromCam());
  }
  setRegisteredFrames(data, std::move(reg), "VisualSFM", out);
  out.cloud = colouredCloud(m.points);
  out.extra["models"] = f.models.size();
  out.extra["registered_images"] = m.cameras.size();
  out.extra["points3d"] = m.points.size();
  ctx.progress(data.frames.size(), data.frames.size());
}

}  // namespace bench
