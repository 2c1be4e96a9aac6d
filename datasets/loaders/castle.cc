// ViSP Castle-simu (Debian package visp-images-data): Images/Image_NNNN.pgm, Depth/Depth_NNNN.bin
// (uint32 height, uint32 width, then uint16 depth, 1/32768 m per unit), CameraPose/Camera_NNN.txt
// (4x4 cMo: model-to-camera; inverted to camera-to-model), Models/chateau.cao, Config/chateau.xml.
#include <filesystem>
#include <fstream>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

Dataset loadCastle(const DatasetSpec& spec) {
  Dataset d;
  d.root = spec.path.empty() ? defaultCastlePath() : spec.path;
  if (!fs::is_directory(fs::path(d.root) / "Images"))
    throw fileError(d.root, 0, "not a Castle-simu folder (no Images/); install the Debian package visp-images-data");
  d.depth_format = DepthFormat::VispBin;
  d.depth_scale = 1.0 / 32768.0;
  const std::vector<std::string> images = listFiles((fs::path(d.root) / "Images").string(), ".pgm");
  for (const std::string& img : images) {
    const std::string name = fs::path(img).stem().string();  // Image_0001
    long long n;
    if (!parseLong(name.substr(name.find('_') + 1), n)) throw fileError(img, 0, "image name has no frame number");
    Frame f;
    f.id = static_cast<std::size_t>(n);
    f.stamp = static_cast<double>(n) / 30.0;
    f.image = img;
    char buf[64];
    std::snprintf(buf, sizeof buf, "Depth_%04lld.bin", n);
    if (fs::exists(fs::path(d.root) / "Depth" / buf)) f.depth = (fs::path(d.root) / "Depth" / buf).string();
    std::snprintf(buf, sizeof buf, "Camera_%03lld.txt", n);
    const fs::path pose = fs::path(d.root) / "CameraPose" / buf;
    if (fs::exists(pose)) {
      const Pose cMo = poseFromRows(readNumbers(pose.string(), 16), pose.string());
      if (!cMo.allFinite()) throw fileError(pose.string(), 0, "pose is not finite");
      f.gt = inverseRigid(cMo);
    }
    d.frames.push_back(f);
  }
  sortFramesById(d);  // Image_2 before Image_10, whatever the zero padding
  std::string xml;
  const fs::path cfg = fs::path(d.root) / "Config" / "chateau.xml";
  if (fs::exists(cfg)) xml = readFile(cfg.string());
  d.K = {xmlNumber(xml, "px", 700), xmlNumber(xml, "py", 700), xmlNumber(xml, "u0", 320), xmlNumber(xml, "v0", 240), 0, 0};
  fillImageSize(d);
  const fs::path model = fs::path(d.root) / "Models" / "chateau.cao";
  if (fs::exists(model)) d.model = model.string();
  return d;
}

}  // namespace bench
