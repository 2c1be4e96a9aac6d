#include "src/io/trajectory_io.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include "src/core/enum_names.h"
#include "src/io/atomic_file.h"
#include "src/io/colmap_model.h"
#include "src/io/nvm.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

// A file's bytes: mapped when it is a regular file (no copy, nothing zeroed: a 200,000-pose file
// is 14 MB), else (a pipe) read as it comes.
class FileText {
 public:
  explicit FileText(const std::string& path) {
    requireReadableFile(path, "trajectory file");
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw fileError(path, 0, "cannot open trajectory file");
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
      void* m = ::mmap(nullptr, static_cast<std::size_t>(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
      if (m != MAP_FAILED) {
        map_ = m;
        size_ = static_cast<std::size_t>(st.st_size);
        ::close(fd);
        return;
      }
    }
    ::close(fd);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw fileError(path, 0, "cannot open trajectory file");
    std::ostringstream all;
    all << in.rdbuf();
    if (in.bad()) throw fileError(path, 0, "cannot read trajectory file");
    copy_ = all.str();
  }
  ~FileText() {
    if (map_) ::munmap(map_, size_);
  }
  FileText(const FileText&) = delete;
  FileText& operator=(const FileText&) = delete;
  std::string_view text() const { return map_ ? std::string_view(static_cast<const char*>(map_), size_) : std::string_view(copy_); }

 private:
  void* map_ = nullptr;
  std::size_t size_ = 0;
  std::string copy_;
};

// Reads numeric rows, skipping blank and '#' / '%' lines; calls reserve(lines) once, then
// row(fields, line_no) with the fields as views into the file's text (no allocation per line or
// field).
template <typename R, typename F>
void forEachRow(const std::string& path, bool commas, R reserve, F row) {
  const FileText file(path);
  const std::string_view text = file.text();
  reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')) + 1);
  std::vector<std::string_view> f;
  long no = 0;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    ++no;
    splitFieldViews(text.substr(pos, end - pos), commas, f);
    pos = end + 1;
    if (f.empty() || f[0][0] == '#' || f[0][0] == '%') continue;
    row(f, no);
  }
}

using Fields = std::vector<std::string_view>;

// The first `need` fields as numbers (into a fixed array: no allocation).
template <std::size_t N>
std::array<double, N> numbers(const Fields& f, const std::string& path, long line, const char* what) {
  if (f.size() < N)
    throw fileError(path, line, std::string("expected ") + std::to_string(N) + " numbers (" + what + "), found " + std::to_string(f.size()));
  std::array<double, N> v{};
  for (std::size_t i = 0; i < N; ++i)
    if (!parseDoubleView(f[i], v[i])) throw fileError(path, line, "'" + clip(std::string(f[i])) + "' is not a number");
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
  static const EnumName<TrajectoryFormat> names[] = {{TrajectoryFormat::Auto, "auto"},     {TrajectoryFormat::Tum, "tum"},
                                                     {TrajectoryFormat::Kitti, "kitti"},   {TrajectoryFormat::Euroc, "euroc"},
                                                     {TrajectoryFormat::Colmap, "colmap"}, {TrajectoryFormat::Nvm, "nvm"}};
  if (const std::optional<TrajectoryFormat> f = enumValue(names, s)) return *f;
  throw Error("unknown trajectory format '" + s + "' (tum, kitti, euroc, colmap, nvm)");
}

TrajectoryFormat detectTrajectoryFormat(const std::string& path) {
  const std::string name = std::filesystem::path(path).filename().string();
  if (name == "images.txt") return TrajectoryFormat::Colmap;
  if (endsWith(name, ".csv")) return TrajectoryFormat::Euroc;
  if (endsWith(name, ".nvm")) return TrajectoryFormat::Nvm;
  requireReadableFile(path, "trajectory file");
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
    throw fileError(
        path, 0, "cannot tell the format from the first line (" + std::to_string(n) + " fields): pass the format (tum, kitti, euroc, colmap, nvm)");
  }
  throw fileError(path, 0, "no poses in file");
}

Trajectory readTrajectory(const std::string& path, TrajectoryFormat fmt, const std::string& times_path) {
  if (fmt == TrajectoryFormat::Auto) fmt = detectTrajectoryFormat(path);
  switch (fmt) {
    case TrajectoryFormat::Tum:
      return readTum(path);
    case TrajectoryFormat::Kitti:
      return readKitti(path, times_path);
    case TrajectoryFormat::Euroc:
      return readEuroc(path);
    case TrajectoryFormat::Colmap:
      return readColmapImages(path);
    case TrajectoryFormat::Nvm:
      return readNvmTrajectory(path);
    case TrajectoryFormat::Auto:
      break;
  }
  throw Error("unreachable trajectory format");
}

// Room for `n` poses (with stamps) and their line numbers.
auto reserveFor(Trajectory& t, std::vector<long>& lines, bool stamps) {
  return [&t, &lines, stamps](std::size_t n) {
    t.poses.reserve(n);
    if (stamps) t.stamps.reserve(n);
    lines.reserve(n);
  };
}

Trajectory readTum(const std::string& path) {
  Trajectory t;
  std::vector<long> lines;
  forEachRow(path, false, reserveFor(t, lines, true), [&](const Fields& f, long no) {
    if (f.size() != 8) throw fileError(path, no, "a TUM line has 8 fields (stamp tx ty tz qx qy qz qw), found " + std::to_string(f.size()));
    const auto v = numbers<8>(f, path, no, "stamp tx ty tz qx qy qz qw");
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
  forEachRow(path, false, reserveFor(t, lines, false), [&](const Fields& f, long no) {
    if (f.size() != 12) throw fileError(path, no, "a KITTI line has 12 numbers (3x4 row-major), found " + std::to_string(f.size()));
    const auto v = numbers<12>(f, path, no, "3x4 row-major pose");
    Pose p = Pose::Identity();
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) p(r, c) = v[static_cast<std::size_t>(r * 4 + c)];
    t.poses.push_back(p);
    lines.push_back(no);
  });
  if (!times_path.empty()) {
    forEachRow(
        times_path, false, [&](std::size_t n) { t.stamps.reserve(n); },
        [&](const Fields& f, long no) { t.stamps.push_back(numbers<1>(f, times_path, no, "time")[0]); });
    if (t.stamps.size() != t.poses.size())
      throw fileError(times_path, 0, std::to_string(t.stamps.size()) + " times for " + std::to_string(t.poses.size()) + " poses in " + path);
  }
  check(t, lines, path);
  return t;
}

Trajectory readEuroc(const std::string& path) {
  Trajectory t;
  std::vector<long> lines;
  forEachRow(path, true, reserveFor(t, lines, true), [&](const Fields& f, long no) {
    // timestamp [ns], p_x, p_y, p_z, q_w, q_x, q_y, q_z, ...
    const auto v = numbers<8>(f, path, no, "timestamp[ns] px py pz qw qx qy qz");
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
  std::sort(entries.begin(), entries.end(),
            [&](const Entry& a, const Entry& b) { return stamps ? a.stamp < b.stamp : a.image->name < b.image->name; });
  Trajectory t;
  std::vector<long> lines;
  for (const Entry& e : entries) {
    if (stamps) t.stamps.push_back(e.stamp);
    t.poses.push_back(inverseRigid(e.image->cam_from_world));  // -> world_from_cam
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
    std::snprintf(buf, sizeof buf, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", t.hasStamps() ? t.stamps[i] : static_cast<double>(i), p[0], p[1],
                  p[2], q[0], q[1], q[2], q[3]);
    out += buf;
  }
  return out;
}

void writeTum(const std::string& path, const Trajectory& t) { writeFileAtomic(path, "# timestamp tx ty tz qx qy qz qw\n" + formatTum(t)); }

}  // namespace bench
