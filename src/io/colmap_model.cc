#include "src/io/colmap_model.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

// Data lines of a COLMAP text file with their line numbers (comments skipped, empty lines kept
// because an image's POINTS2D line may be empty).
std::vector<std::pair<long, std::string>> dataLines(const std::string& path) { return readLines(path, "COLMAP model file", false, true); }

double num(const std::string& s, const std::string& path, long line) {
  double v;
  if (!parseDouble(s, v)) throw fileError(path, line, "'" + clip(s) + "' is not a number");
  return v;
}

// An id or index: a whole number (COLMAP writes -1 for "none").
long id(const std::string& s, const std::string& path, long line) {
  long long v;
  if (!parseLong(s, v) || v < -1) throw fileError(path, line, "'" + clip(s) + "' is not an id (a whole number)");
  return static_cast<long>(v);
}
}  // namespace

std::vector<ColmapImage> readColmapImagesFile(const std::string& imgs) {
  std::vector<ColmapImage> out;
  const auto il = dataLines(imgs);
  for (std::size_t k = 0; k < il.size(); ++k) {
    const auto& [no, l] = il[k];
    if (l.empty()) continue;
    const auto f = splitFields(l);
    if (f.size() < 10) throw fileError(imgs, no, "expected IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME");
    ColmapImage im;
    im.line = no;
    im.id = id(f[0], imgs, no);
    double v[7];
    for (int i = 0; i < 7; ++i) v[i] = num(f[static_cast<std::size_t>(i + 1)], imgs, no);
    const std::string q = quaternionProblem(v[1], v[2], v[3], v[0]);
    if (!q.empty()) throw fileError(imgs, no, q);
    im.cam_from_world = poseFromQuaternion(Vec3(v[4], v[5], v[6]), v[1], v[2], v[3], v[0]);
    im.camera_id = id(f[8], imgs, no);
    im.name = f[9];
    if (k + 1 < il.size()) {
      const auto& [pno, pl] = il[k + 1];
      const auto p = splitFields(pl);
      if (p.size() % 3 != 0) throw fileError(imgs, pno, "POINTS2D line must hold triples X Y POINT3D_ID");
      for (std::size_t i = 0; i < p.size(); i += 3) {
        im.points2d.push_back({num(p[i], imgs, pno), num(p[i + 1], imgs, pno)});
        im.point3d_ids.push_back(id(p[i + 2], imgs, pno));
      }
      ++k;
    }
    out.push_back(std::move(im));
  }
  return out;
}

ColmapModel readColmapModel(const std::string& dir) {
  ColmapModel m;
  const std::string cams = (fs::path(dir) / "cameras.txt").string();
  if (fs::exists(cams))
    for (const auto& [no, l] : dataLines(cams)) {
      if (l.empty()) continue;
      const auto f = splitFields(l);
      if (f.size() < 5) throw fileError(cams, no, "expected CAMERA_ID MODEL WIDTH HEIGHT PARAMS[]");
      ColmapCamera c;
      c.id = id(f[0], cams, no);
      c.model = f[1];
      c.width = static_cast<int>(num(f[2], cams, no));
      c.height = static_cast<int>(num(f[3], cams, no));
      for (std::size_t i = 4; i < f.size(); ++i) c.params.push_back(num(f[i], cams, no));
      m.cameras.push_back(c);
    }
  m.images = readColmapImagesFile((fs::path(dir) / "images.txt").string());
  const std::string pts = (fs::path(dir) / "points3D.txt").string();
  if (fs::exists(pts))
    for (const auto& [no, l] : dataLines(pts)) {
      if (l.empty()) continue;
      const auto f = splitFields(l);
      if (f.size() < 8 || (f.size() - 8) % 2 != 0) throw fileError(pts, no, "expected POINT3D_ID X Y Z R G B ERROR TRACK[]");
      ColmapPoint p;
      p.id = id(f[0], pts, no);
      p.xyz = Vec3(num(f[1], pts, no), num(f[2], pts, no), num(f[3], pts, no));
      for (int i = 0; i < 3; ++i) p.rgb[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(num(f[static_cast<std::size_t>(4 + i)], pts, no));
      p.error = num(f[7], pts, no);
      for (std::size_t i = 8; i + 1 < f.size(); i += 2) p.track.emplace_back(id(f[i], pts, no), id(f[i + 1], pts, no));
      m.points.push_back(std::move(p));
    }
  return m;
}

void writeColmapModel(const std::string& dir, const ColmapModel& m) {
  fs::create_directories(dir);
  std::ostringstream c;
  c << "# Camera list with one line of data per camera:\n#   CAMERA_ID, MODEL, WIDTH, HEIGHT, PARAMS[]\n# Number of cameras: " << m.cameras.size()
    << "\n";
  c.precision(17);
  for (const auto& cam : m.cameras) {
    c << cam.id << " " << cam.model << " " << cam.width << " " << cam.height;
    for (double p : cam.params) c << " " << p;
    c << "\n";
  }
  writeFileAtomic((fs::path(dir) / "cameras.txt").string(), c.str());
  std::ostringstream i;
  i.precision(17);
  i << "# Image list with two lines of data per image:\n#   IMAGE_ID, QW, QX, QY, QZ, TX, TY, TZ, CAMERA_ID, NAME\n"
       "#   POINTS2D[] as (X, Y, POINT3D_ID)\n# Number of images: "
    << m.images.size() << "\n";
  for (const auto& im : m.images) {
    const Eigen::Vector4d q = quaternionFromRotation(im.cam_from_world.block<3, 3>(0, 0));
    const Vec3 t = im.cam_from_world.block<3, 1>(0, 3);
    i << im.id << " " << q[3] << " " << q[0] << " " << q[1] << " " << q[2] << " " << t[0] << " " << t[1] << " " << t[2] << " " << im.camera_id << " "
      << im.name << "\n";
    for (std::size_t k = 0; k < im.points2d.size(); ++k)
      i << (k ? " " : "") << im.points2d[k][0] << " " << im.points2d[k][1] << " " << im.point3d_ids[k];
    i << "\n";
  }
  writeFileAtomic((fs::path(dir) / "images.txt").string(), i.str());
  std::ostringstream p;
  p.precision(17);
  p << "# 3D point list with one line of data per point:\n#   POINT3D_ID, X, Y, Z, R, G, B, ERROR, TRACK[] as (IMAGE_ID, POINT2D_IDX)\n"
       "# Number of points: "
    << m.points.size() << "\n";
  for (const auto& pt : m.points) {
    p << pt.id << " " << pt.xyz[0] << " " << pt.xyz[1] << " " << pt.xyz[2] << " " << int(pt.rgb[0]) << " " << int(pt.rgb[1]) << " " << int(pt.rgb[2])
      << " " << pt.error;
    for (const auto& [im, kp] : pt.track) p << " " << im << " " << kp;
    p << "\n";
  }
  writeFileAtomic((fs::path(dir) / "points3D.txt").string(), p.str());
}

}  // namespace bench
