#include "src/io/trajectory_io.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/io/colmap_model.h"
#include "src/io/nvm.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

// Reads numeric rows, skipping blank and '#' lines; calls row(fields, line_no).
template <typename F>
void forEachRow(const std::string& path, bool commas, F row) {
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open trajectory file");
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == '%') continue;
    row(splitFields(t, commas), no);
  }
}

std::vector<double> numbers(const std::vector<std::string>& f, const std::string& path, long line, std::size_t need,
                            const char* what) {
  if (f.size() < need)
    throw fileError(path, line, std::string("expected ") + std::to_string(need) + " numbers (" + what + "), found " +
                                    std::to_string(f.size()));
  std::vector<double> v(need);
  for (std::size_t i = 0; i < need; ++i)
    if (!parseDouble(f[i], v[i])) throw fileError(path, line, "'" + clip(f[i]) + "' is not a number");
  return v;
}

void checkQuaternion(double qx, double qy, double qz, double qw, const std::string& path, long line) {
  const std::string q = quaternionProblem(qx, qy, qz, qw);
  if (!q.empty()) throw fileError(path, line, q);
}

void check(const Trajectory& t, const std::vector<long>& lines, const std::string& path) {
  if (t.empty()) throw fileError(path, 0, "no poses in file");
  const TrajectoryProblem p = checkTrajectory(t);
  if (!p.ok()) throw fileError(path, lines[static_cast<std::size_t>(p.index)], p.reason);
}

}  // namespace

TrajectoryFormat parseTrajectoryFormat(const std::string& s) {
  if (s == "auto") return TrajectoryFormat::Auto;
  if (s == "tum") return TrajectoryFormat::Tum;
  if (s == "kitti") return TrajectoryFormat::Kitti;
  if (s == "euroc") return TrajectoryFormat::Euroc;
  if (s == "colmap") return TrajectoryFormat::Colmap;
  if (s == "nvm") return TrajectoryFormat::Nvm;
  throw Error("unknown trajectory format '" + s + "' (tum, kitti, euroc, colmap, nvm)");
}

TrajectoryFormat detectTrajectoryFormat(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  if (name == "images.txt") return TrajectoryFormat::Colmap;
  if (endsWith(name, ".csv")) return TrajectoryFormat::Euroc;
  if (endsWith(name, ".nvm")) return TrajectoryFormat::Nvm;
  std::ifstream in(path);
  if (!in) throw fileError(path, 0, "cannot open trajectory file");
  std::string line;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    if (startsWith(t, "NVM_V3")) return TrajectoryFormat::Nvm;
    const std::size_t n = splitFields(t).size();
    if (n == 12) return TrajectoryFormat::Kitti;
    if (n == 8) return TrajectoryFormat::Tum;
    throw fileError(path, 0, "cannot tell the format from the first line (" + std::to_string(n) +
                                 " fields): pass the format (tum, kitti, euroc, colmap, nvm)");
  }
  throw fileError(path, 0, "no poses in file");
}

Trajectory readTrajectory(const std::string& path, TrajectoryFormat fmt, const std::string& times_path) {
  if (fmt == TrajectoryFormat::Auto) fmt = detectTrajectoryFormat(path);
  switch (fmt) {
    case TrajectoryFormat::Tum: return readTum(path);
    case TrajectoryFormat::Kitti: return readKitti(path, times_path);
    case TrajectoryFormat::Euroc: return readEuroc(path);
    case TrajectoryFormat::Colmap: return readColmapImages(path);
    case TrajectoryFormat::Nvm: return readNvmTrajectory(path);
    case TrajectoryFormat::Auto: break;
  }
  throw Error("unreachable trajectory format");
}

Trajectory readTum(const std::string& path) {
  Trajectory t;
  std::vector<long> lines;
  forEachRow(path, false, [&](const std::vector<std::string>& f, long no) {
    if (f.size() != 8) throw fileError(path, no, "a TUM line has 8 fields (stamp tx ty tz qx qy qz qw), found " + std::to_string(f.size()));
    const std::vector<double> v = numbers(f, path, no, 8, "stamp tx ty tz qx qy qz qw");
    checkQuaternion(v[4], v[5], v[6], v[7], path, no);
    t.push(v[0], poseFromQuaternion(Vec3(v[1], v[2], v[3]), v[4], v[5], v[6], v[7]));
    lines.push_back(no);
  });
  check(t, lines, path);
  return t;
}

Trajectory readKitti(const std::string& path, const std::string& times_path) {
  Trajectory t;
  std::vector<long> lines;
  forEachRow(path, false, [&](const std::vector<std::string>& f, long no) {
    if (f.size() != 12) throw fileError(path, no, "a KITTI line has 12 numbers (3x4 row-major), found " + std::to_string(f.size()));
    const std::vector<double> v = numbers(f, path, no, 12, "3x4 row-major pose");
    Pose p = Pose::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) p(r, c) = v[static_cast<std::size_t>(r * 4 + c)];
    t.poses.push_back(p);
    lines.push_back(no);
  });
  if (!times_path.empty()) {
    forEachRow(times_path, false, [&](const std::vector<std::string>& f, long no) {
      t.stamps.push_back(numbers(f, times_path, no, 1, "time")[0]);
    });
    if (t.stamps.size() != t.poses.size())
      throw fileError(times_path, 0, std::to_string(t.stamps.size()) + " times for " + std::to_string(t.poses.size()) +
                                         " poses in " + path);
  }
  check(t, lines, path);
  return t;
}

Trajectory readEuroc(const std::string& path) {
  Trajectory t;
  std::vector<long> lines;
  forEachRow(path, true, [&](const std::vector<std::string>& f, long no) {
    // timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...
    const std::vector<double> v = numbers(f, path, no, 8, "timestamp[ns] px py pz qw qx qy qz");
    checkQuaternion(v[5], v[6], v[7], v[4], path, no);
    t.push(v[0] / 1e9, poseFromQuaternion(Vec3(v[1], v[2], v[3]), v[5], v[6], v[7], v[4]));
    lines.push_back(no);
  });
  check(t, lines, path);
  return t;
}

Trajectory readColmapImages(const std::string& path) {
  struct Entry {
    const ColmapImage* image;
    double stamp;
    bool has_stamp;
  };
  const std::vector<ColmapImage> images = readColmapImagesFile(path);
  std::vector<Entry> entries;
  for (const ColmapImage& im : images) {
    Entry e{&im, 0.0, false};
    e.has_stamp = parseDouble(std::filesystem::path(im.name).stem().string(), e.stamp);
    entries.push_back(e);
  }
  const bool stamps = !entries.empty() && std::all_of(entries.begin(), entries.end(), [](const Entry& e) { return e.has_stamp; });
  std::sort(entries.begin(), entries.end(), [&](const Entry& a, const Entry& b) {
    return stamps ? a.stamp < b.stamp : a.image->name < b.image->name;
  });
  Trajectory t;
  std::vector<long> lines;
  for (const Entry& e : entries) {
    if (stamps) t.stamps.push_back(e.stamp);
    t.poses.push_back(inverseRigid(e.image->world_to_camera));  // world-to-camera -> camera-to-world
    lines.push_back(e.image->line);
  }
  check(t, lines, path);
  return t;
}

std::string formatTum(const Trajectory& t) {
  std::string out;
  out.reserve(t.size() * 100);
  char buf[256];
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Eigen::Vector4d q = quaternionFromRotation(t.poses[i].block<3, 3>(0, 0));
    const Vec3 p = t.position(i);
    std::snprintf(buf, sizeof buf, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", t.hasStamps() ? t.stamps[i] : static_cast<double>(i),
                  p[0], p[1], p[2], q[0], q[1], q[2], q[3]);
    out += buf;
  }
  return out;
}

void writeTum(const std::string& path, const Trajectory& t) { writeFileAtomic(path, "# timestamp tx ty tz qx qy qz qw\n" + formatTum(t)); }

}  // namespace bench
