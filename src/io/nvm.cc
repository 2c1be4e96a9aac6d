#include "src/io/nvm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "src/io/atomic_file.h"
#include "src/util/error.h"
#include "src/util/text.h"

namespace bench {
namespace {

constexpr long kMaxCount = 100000000;  // cameras, points or measurements of one entry

// Whitespace-separated tokens with the line each is on.
class Tokens {
 public:
  Tokens(const std::string& text, std::string path) : path_(std::move(path)) {
    long line = 1;
    std::size_t i = 0;
    while (i < text.size()) {
      const char c = text[i];
      if (c == '\n') {
        ++line;
        ++i;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++i;
      } else {
        const std::size_t j = text.find_first_of(" \t\r\n", i);
        const std::size_t end = j == std::string::npos ? text.size() : j;
        tokens_.push_back({text.substr(i, end - i), line});
        i = end;
      }
    }
  }
  bool done() const { return next_ >= tokens_.size(); }
  long line() const { return next_ < tokens_.size() ? tokens_[next_].second : (tokens_.empty() ? 1 : tokens_.back().second); }
  const std::string& peek() const { return tokens_.at(next_).first; }
  std::string text(const char* what) {
    if (done()) throw fileError(path_, line(), std::string("the file ends where ") + what + " should be");
    return tokens_[next_++].first;
  }
  double number(const char* what) {
    const long at = line();
    const std::string t = text(what);
    double v;
    if (!parseDouble(t, v) || !std::isfinite(v)) throw fileError(path_, at, std::string(what) + ": '" + clip(t) + "' is not a finite number");
    return v;
  }
  long count(const char* what, long max = kMaxCount) {
    const long at = line();
    const std::string t = text(what);
    long long v;
    if (!parseLong(t, v) || v < 0 || v > max)
      throw fileError(path_, at, std::string(what) + ": '" + clip(t) + "' is not a count in [0, " + std::to_string(max) + "]");
    return static_cast<long>(v);
  }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::vector<std::pair<std::string, long>> tokens_;
  std::size_t next_ = 0;
};

NvmModel readModel(Tokens& t, long cameras) {
  NvmModel m;
  for (long i = 0; i < cameras; ++i) {
    NvmCamera c;
    c.line = t.line();
    c.name = t.text("the image name");
    c.focal = t.number("focal length");
    if (!(c.focal > 0)) throw fileError(t.path(), c.line, "focal length must be positive");
    const double qw = t.number("qw"), qx = t.number("qx"), qy = t.number("qy"), qz = t.number("qz");
    const std::string q = quaternionProblem(qx, qy, qz, qw);
    if (!q.empty()) throw fileError(t.path(), c.line, "camera " + c.name + ": " + q);
    c.rotation = Eigen::Quaterniond(qw, qx, qy, qz).normalized();
    for (int k = 0; k < 3; ++k) c.center[k] = t.number("camera centre");
    c.radial = t.number("radial distortion");
    const long at = t.line();
    if (t.text("the 0 ending a camera") != "0") throw fileError(t.path(), at, "a camera line ends with 0");
    m.cameras.push_back(std::move(c));
  }
  const long points = t.done() ? 0 : t.count("the number of points");
  for (long i = 0; i < points; ++i) {
    NvmPoint p;
    for (int k = 0; k < 3; ++k) p.xyz[k] = t.number("point coordinate");
    for (int k = 0; k < 3; ++k) p.rgb[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(t.count("colour", 255));
    const long n = t.count("the number of measurements");
    for (long k = 0; k < n; ++k) {
      NvmMeasurement me;
      const long at = t.line();
      me.image = t.count("image index");
      if (me.image >= cameras)
        throw fileError(t.path(), at,
                        "measurement of image " + std::to_string(me.image) + " but the model has " + std::to_string(cameras) + " cameras");
      me.feature = t.count("feature index");
      me.x = t.number("measurement x");
      me.y = t.number("measurement y");
      p.measurements.push_back(me);
    }
    m.points.push_back(std::move(p));
  }
  return m;
}
}  // namespace

Pose NvmCamera::worldFromCam() const { return makePose(rotation.toRotationMatrix().transpose(), center); }

const NvmModel& NvmFile::largest() const {
  const NvmModel* best = nullptr;
  for (const NvmModel& m : models)
    if (!best || m.cameras.size() > best->cameras.size()) best = &m;
  if (!best || best->cameras.empty()) throw Error("the NVM file holds no camera");
  return *best;
}

NvmFile readNvm(const std::string& path) {
  Tokens t(readFile(path), path);
  NvmFile f;
  if (t.done() || t.peek() != "NVM_V3") throw fileError(path, 1, "not an NVM file (it starts with NVM_V3)");
  t.text("NVM_V3");
  if (!t.done() && t.peek() == "FixedK") {
    t.text("FixedK");
    std::array<double, 4> k{};
    for (double& v : k) v = t.number("FixedK fx cx fy cy");
    f.fixed_k = k;
  }
  while (!t.done()) {
    if (t.peek()[0] == '#') break;  // VisualSFM's trailer ("#the last part of NVM file points to the PLY files")
    const long cameras = t.count("the number of cameras");
    if (cameras == 0) break;
    f.models.push_back(readModel(t, cameras));
  }
  return f;
}

void writeNvm(const std::string& path, const NvmFile& f) {
  std::ostringstream o;
  o.precision(17);
  o << "NVM_V3";
  if (f.fixed_k) o << " FixedK " << (*f.fixed_k)[0] << " " << (*f.fixed_k)[1] << " " << (*f.fixed_k)[2] << " " << (*f.fixed_k)[3];
  o << "\n\n";
  for (const NvmModel& m : f.models) {
    o << m.cameras.size() << "\n";
    for (const NvmCamera& c : m.cameras)
      o << c.name << " " << c.focal << " " << c.rotation.w() << " " << c.rotation.x() << " " << c.rotation.y() << " " << c.rotation.z() << " "
        << c.center.x() << " " << c.center.y() << " " << c.center.z() << " " << c.radial << " 0\n";
    o << "\n" << m.points.size() << "\n";
    for (const NvmPoint& p : m.points) {
      o << p.xyz.x() << " " << p.xyz.y() << " " << p.xyz.z() << " " << int(p.rgb[0]) << " " << int(p.rgb[1]) << " " << int(p.rgb[2]) << " "
        << p.measurements.size();
      for (const NvmMeasurement& me : p.measurements) o << " " << me.image << " " << me.feature << " " << me.x << " " << me.y;
      o << "\n";
    }
    o << "\n";
  }
  o << "0\n";
  writeFileAtomic(path, o.str());
}

Trajectory readNvmTrajectory(const std::string& path) {
  const NvmFile f = readNvm(path);
  std::vector<const NvmCamera*> cams;
  for (const NvmCamera& c : f.largest().cameras) cams.push_back(&c);
  std::vector<double> stamps(cams.size());
  bool numbered = true;
  for (std::size_t i = 0; i < cams.size(); ++i) numbered = numbered && parseDouble(std::filesystem::path(cams[i]->name).stem().string(), stamps[i]);
  std::vector<std::size_t> order(cams.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return numbered ? stamps[a] < stamps[b] : cams[a]->name < cams[b]->name; });
  Trajectory t;
  for (std::size_t i : order) {
    if (numbered) t.stamps.push_back(stamps[i]);
    t.poses.push_back(cams[i]->worldFromCam());
  }
  for (std::size_t k = 1; numbered && k < order.size(); ++k)
    if (stamps[order[k]] == stamps[order[k - 1]])
      throw fileError(path, cams[order[k]]->line, "two cameras have the stamp " + fixed(stamps[order[k]], 6) + " (" + cams[order[k]]->name + ")");
  return t;
}

}  // namespace bench
