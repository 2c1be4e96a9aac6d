#include "pipelines/vsfm/vsfm_options.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>

namespace bench {
namespace fs = std::filesystem;

const OptionTable<VsfmOptions>& VsfmOptions::table() {
  using O = VsfmOptions;
  static const OptionTable<O> t =
      OptionTable<O>()
          .text("binary", &O::binary, "the VisualSFM executable (a path, or a name on PATH)", true)
          .choice("calibration", &O::calibration, {"fixed", "shared", "free"},
                  "fixed: the dataset's intrinsics (+k=fx,cx,fy,cy); shared: one calibration estimated for all images; free: per image")
          .text("extra_args", &O::extra_args, "appended to VisualSFM's command line (split at spaces)");
  return t;
}

VsfmOptions VsfmOptions::parse(Params& p) { return table().parsed(p); }

std::string findExecutable(const std::string& binary) {
  if (binary.find('/') != std::string::npos) return ::access(binary.c_str(), X_OK) == 0 ? fs::absolute(binary).string() : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    const std::size_t end = std::min(dirs.find(':', start), dirs.size());
    const fs::path p = fs::path(dirs.substr(start, end - start).empty() ? "." : dirs.substr(start, end - start)) / binary;
    if (::access(p.c_str(), X_OK) == 0 && fs::is_regular_file(p)) return p.string();
    start = end + 1;
  }
  return "";
}

nlohmann::json toolVersionsOf(const VsfmOptions& opts) {
  // VisualSFM prints no version; the executable is named (and its size) so a change shows.
  const std::string exe = findExecutable(opts.binary);
  if (exe.empty()) return {{"visualsfm", ""}};
  std::error_code ec;
  return {{"visualsfm", exe + " (" + std::to_string(fs::file_size(exe, ec)) + " bytes)"}};
}

std::string unmetRequirementOf(const VsfmOptions& opts, const Dataset& data) {
  if (opts.calibration == "fixed" && data.perFrameIntrinsics())
    return "dataset '" + data.name + "' has images with intrinsics of their own; calibration: fixed passes one camera (use calibration: free)";
  return "";
}

}  // namespace bench
