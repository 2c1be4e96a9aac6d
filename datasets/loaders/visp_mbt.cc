// ViSP model-based tracking sequences (Debian package visp-images-data, ViSP-images/mbt): the
// images in DIR/NAME/imageNNNN.pgm beside DIR/NAME.xml (camera: px py u0 v0), DIR/NAME.cao (or
// .wrl) and DIR/NAME.init / NAME.0.pos for the tracker's initialisation. No depth, no ground truth.
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace fs = std::filesystem;

Dataset loadVispMbt(const DatasetSpec& spec) {
  Dataset d;
  const fs::path dir = fs::path(spec.path).lexically_normal();
  const fs::path base = dir.parent_path() / dir.filename();  // DIR/NAME (no trailing slash)
  d.root = base.parent_path().string();
  const std::string xml_path = base.string() + ".xml";
  if (!fs::exists(xml_path))
    throw fileError(xml_path, 0, "the camera settings of the sequence are missing (ViSP mbt layout: NAME/ images beside NAME.xml)");
  const std::string xml = readFile(xml_path);
  const double px = xmlNumber(xml, "px", 0), py = xmlNumber(xml, "py", 0);
  if (!(px > 0 && py > 0)) throw fileError(xml_path, 0, "no <camera> with <px> and <py>");
  d.K = {px, py, xmlNumber(xml, "u0", 0), xmlNumber(xml, "v0", 0), 0, 0};
  std::vector<std::string> images = listFiles(base.string(), ".pgm");
  if (images.empty()) images = listFiles(base.string(), ".png");
  long k = 0;
  for (const std::string& img : images) {
    Frame f;
    f.id = static_cast<std::size_t>(k);
    f.stamp = static_cast<double>(k) / 30.0;
    f.image = img;
    d.frames.push_back(f);
    ++k;
  }
  fillImageSize(d);
  for (const char* ext : {".cao", ".wrl"})
    if (fs::exists(base.string() + ext)) {
      d.model = base.string() + ext;
      break;
    }
  return d;
}

}  // namespace bench
