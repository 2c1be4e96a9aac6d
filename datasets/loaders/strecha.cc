// Strecha multi-view sets: SET/images/NNNN.jpg and SET/gt_dense_cameras/NNNN.jpg.camera, each
// camera file holding K (3x3), 3 distortion terms, R (camera-to-world), C (centre), width height.
#include <filesystem>

#include "datasets/loaders/loader_util.h"
#include "datasets/loaders/registry.h"
#include "src/util/error.h"

namespace bench {

Dataset loadStrecha(const DatasetSpec& spec) {
  namespace fs = std::filesystem;
  Dataset d;
  d.root = spec.path;
  const std::string images = (fs::path(spec.path) / "images").string();
  const std::string cams = (fs::path(spec.path) / "gt_dense_cameras").string();
  if (!fs::is_directory(images)) throw fileError(images, 0, "missing: a Strecha set has an images/ folder");
  std::vector<std::string> files = listFiles(images, ".jpg");
  for (const std::string& e : listFiles(images, ".png")) files.push_back(e);
  std::size_t id = 0;
  for (const std::string& img : files) {
    Frame f;
    f.id = id;
    f.stamp = static_cast<double>(id);
    f.image = img;
    ++id;
    const std::string cam = (fs::path(cams) / (fs::path(img).filename().string() + ".camera")).string();
    if (fs::exists(cam)) {
      const std::vector<double> v = readNumbers(cam, 26);
      Mat3 R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = v[static_cast<std::size_t>(12 + r * 3 + c)];
      const std::string problem = rotationProblem(R);
      if (!problem.empty()) throw fileError(cam, 0, "camera rotation: " + problem);
      f.gt = makePose(R, Vec3(v[21], v[22], v[23]));
      const Intrinsics K{v[0], v[4], v[2], v[5], static_cast<int>(v[24]), static_cast<int>(v[25])};
      if (!d.K.valid()) d.K = K;
      // Images of another size or camera keep their own intrinsics.
      else if (K.fx != d.K.fx || K.fy != d.K.fy || K.cx != d.K.cx || K.cy != d.K.cy || K.width != d.K.width || K.height != d.K.height)
        f.K = K;
      if (!f.gt->allFinite()) throw fileError(cam, 0, "camera pose is not finite");
    }
    d.frames.push_back(f);
  }
  fillImageSize(d);
  return d;
}

}  // namespace bench
