#include "datasets/synthetic/generator.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <mutex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <thread>

#include "datasets/synthetic/corridor_scene.h"
#include "datasets/synthetic/courtyard_scene.h"
#include "datasets/synthetic/kinect_depth.h"
#include "datasets/synthetic/renderer.h"
#include "datasets/synthetic/ring_scene.h"
#include "datasets/synthetic/room_scene.h"
#include "src/core/trajectory.h"
#include "src/io/atomic_file.h"
#include "src/io/json_file.h"
#include "src/io/ply.h"
#include "src/io/trajectory_io.h"
#include "src/util/error.h"
#include "src/util/parallel.h"
#include "src/util/text.h"

namespace bench {
namespace {
namespace fs = std::filesystem;

Intrinsics intrinsicsFor(const SyntheticOptions& o) {
  const double f = o.focal * o.width / 640.0;
  return {f, f, (o.width - 1) / 2.0, (o.height - 1) / 2.0, o.width, o.height};
}

std::string stampName(double t) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6f", t);
  return b;
}

void writeMesh(const std::string& path, const QuadScene& s) {
  TriangleMesh m;
  for (const Quad& q : s.quads) {
    const int b = static_cast<int>(m.vertices.size());
    if (q.triangle) {
      m.vertices.push_back(q.origin);
      m.vertices.push_back(q.origin + q.axis_u);
      m.vertices.push_back(q.origin + q.axis_v);
      m.triangles.push_back({b, b + 1, b + 2});
      continue;
    }
    m.vertices.push_back(q.origin);
    m.vertices.push_back(q.origin + q.axis_u);
    m.vertices.push_back(q.origin + q.axis_u + q.axis_v);
    m.vertices.push_back(q.origin + q.axis_v);
    m.triangles.push_back({b, b + 1, b + 2});  // counter-clockwise about the normal
    m.triangles.push_back({b, b + 2, b + 3});
  }
  writePly(path, m);
}

void writeDoorModel(const std::string& path, const QuadScene& s) {
  std::ostringstream pts, faces;
  int np = 0, nf = 0;
  for (const Quad& q : s.quads) {
    if (!q.door) continue;
    const Vec3 c[4] = {q.origin, q.origin + q.axis_u, q.origin + q.axis_u + q.axis_v, q.origin + q.axis_v};
    for (const Vec3& p : c) pts << p.x() << " " << p.y() << " " << p.z() << "\n";
    faces << "4 " << np << " " << np + 1 << " " << np + 2 << " " << np + 3 << "\n";
    np += 4;
    ++nf;
  }
  std::ostringstream o;
  o << "V1\n# Door frames of the synthetic corridor (leaf and jambs of each door), world frame, metres.\n"
    << "# 3D Points\n"
    << np << "\n"
    << pts.str() << "# 3D Lines\n0\n# Faces from 3D lines\n0\n# Faces from 3D points\n"
    << nf << "\n"
    << faces.str() << "# 3D cylinders\n0\n# 3D circles\n0\n";
  writeFileAtomic(path, o.str());
}
}  // namespace

namespace {
// The folder holds a dataset this generator made (synthetic.json, its marker), or nothing.
enum class Ownership { Empty, Ours, Foreign };
Ownership ownership(const fs::path& dir) {
  if (!fs::exists(dir)) return Ownership::Empty;
  if (!fs::is_directory(dir)) return Ownership::Foreign;
  if (fs::exists(dir / "synthetic.json")) return Ownership::Ours;
  return fs::is_empty(dir) ? Ownership::Empty : Ownership::Foreign;
}

void writeSyntheticInto(const std::string& dir, const SyntheticOptions& o) {
  fs::create_directories(fs::path(dir) / "rgb");
  fs::create_directories(fs::path(dir) / "depth");
  fs::remove(fs::path(dir) / "synthetic.json");  // incomplete until the manifest is back
  QuadScene scene;
  Trajectory gt;
  if (o.scene == "courtyard") {
    const CourtyardScene yard = makeCourtyard(o.seed);
    for (int i = 0; i < o.frames; ++i) gt.push(1000.0 + i / o.fps, courtyardCameraPose(yard, static_cast<double>(i) / o.frames));
    scene = yard;
  } else if (o.scene == "ring") {
    const double spacing = (o.ring_spacing > 0 ? o.ring_spacing : 360.0 / o.frames) * M_PI / 180.0;
    const RingScene ring = makeRing(o.seed, o.ring_object_size, o.ring_texture, spacing, o.focal * o.width / 640.0, o.height);
    for (int i = 0; i < o.frames; ++i) gt.push(1000.0 + i / o.fps, ringCameraPose(ring, i));
    scene = ring;
  } else if (o.scene == "room") {
    const RoomScene room = makeRoom(o.seed);
    for (int i = 0; i < o.frames; ++i) gt.push(1000.0 + i / o.fps, roomCameraPose(room, i / o.fps));
    scene = room;
  } else {
    const CorridorScene corridor = makeCorridor(o.seed);
    for (int i = 0; i < o.frames; ++i) gt.push(1000.0 + i / o.fps, corridorCameraPose(corridor, static_cast<double>(i) / (o.frames - 1)));
    scene = corridor;
  }
  const Intrinsics K = intrinsicsFor(o);
  const Vec3 depth_offset(o.depth_offset_x, o.depth_offset_y, o.depth_offset_z);

  std::atomic<int> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    for (int i = next++; i < o.frames; i = next++) {
      try {
        const Pose& world_from_cam = gt.poses[static_cast<std::size_t>(i)];
        RenderedView v = renderView(scene, K, world_from_cam);
        Pose cam_from_depth = Pose::Identity();
        cam_from_depth.block<3, 1>(0, 3) = depth_offset;
        const Pose world_from_depth = world_from_cam * cam_from_depth;
        // What the depth camera sees (its reflectance too, for the Kinect model).
        const RenderedView ir = depth_offset != Vec3::Zero() ? renderView(scene, K, world_from_depth) : v;
        v.depth = ir.depth;
        std::mt19937 rng(o.seed * 7919u + static_cast<unsigned>(i));
        if (o.depth_model == "kinect") {
          const KinectModel km;
          Pose depth_from_projector = Pose::Identity();
          depth_from_projector(0, 3) = km.baseline_m;
          const cv::Mat projector = renderView(scene, K, world_from_depth * depth_from_projector).depth;
          v.depth = kinectDepth(ir.depth, projector, ir.color, K, km, static_cast<std::uint64_t>(o.seed) * 1000003u + static_cast<std::uint64_t>(i));
        }
        if (o.image_noise > 0) {
          cv::Mat noise(v.color.size(), CV_32FC3);
          cv::theRNG().state = static_cast<std::uint64_t>(rng()) | 1u;  // per-thread RNG, seeded per frame
          cv::randn(noise, 0, o.image_noise);
          cv::Mat f;
          v.color.convertTo(f, CV_32FC3);
          f += noise;
          f.convertTo(v.color, CV_8UC3);
        }
        cv::Mat depth16(v.depth.size(), CV_16U);
        std::normal_distribution<double> N(0.0, 1.0);
        for (int y = 0; y < v.depth.rows; ++y)
          for (int x = 0; x < v.depth.cols; ++x) {
            double z = v.depth.at<float>(y, x);
            if (z > 0 && o.depth_noise > 0) z += N(rng) * o.depth_noise * z * z;
            const double units = std::round(z * 5000.0);
            depth16.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(units <= 0 || units > 65535 ? 0 : units);
          }
        const std::string name = stampName(gt.stamps[static_cast<std::size_t>(i)]) + ".png";
        if (!cv::imwrite((fs::path(dir) / "rgb" / name).string(), v.color) || !cv::imwrite((fs::path(dir) / "depth" / name).string(), depth16))
          throw Error("cannot write images into " + dir);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
      }
    }
  };
  const unsigned n = std::max(1u, std::thread::hardware_concurrency());
  runWorkers(static_cast<int>(n), worker);
  if (failure) std::rethrow_exception(failure);

  std::ostringstream rgb, depth;
  rgb << "# color images\n# synthetic " << o.scene << "\n# timestamp filename\n";
  depth << "# depth maps\n# synthetic " << o.scene << "\n# timestamp filename\n";
  for (double t : gt.stamps) {
    rgb << stampName(t) << " rgb/" << stampName(t) << ".png\n";
    depth << stampName(t) << " depth/" << stampName(t) << ".png\n";
  }
  writeFileAtomic((fs::path(dir) / "rgb.txt").string(), rgb.str());
  writeFileAtomic((fs::path(dir) / "depth.txt").string(), depth.str());
  writeTum((fs::path(dir) / "groundtruth.txt").string(), gt);
  char intr[256];
  std::snprintf(intr, sizeof intr, "# fx fy cx cy (pixels), image %dx%d, depth factor 5000\n%.6f %.6f %.6f %.6f\n", K.width, K.height, K.fx, K.fy,
                K.cx, K.cy);
  writeFileAtomic((fs::path(dir) / "intrinsics.txt").string(), intr);
  writeMesh((fs::path(dir) / "mesh.ply").string(), scene);
  if (std::any_of(scene.quads.begin(), scene.quads.end(), [](const Quad& q) { return q.door; }))
    writeDoorModel((fs::path(dir) / "doors.cao").string(), scene);  // a model for the tracker, where the scene has doors
  writeJsonFile((fs::path(dir) / "synthetic.json").string(), o.toJson(), 2);
}

// Renders into a sibling folder of its own, then moves it into place: an interrupted generation
// leaves no half dataset under `dir`.
void generateInPlace(const std::string& dir, const SyntheticOptions& o) {
  const fs::path target = fs::path(dir).lexically_normal();
  const fs::path tmp = target.string() + ".generating-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  try {
    writeSyntheticInto(tmp.string(), o);
    if (fs::exists(target)) fs::remove_all(target);  // empty, or a dataset of ours (checked by the callers)
    if (target.has_parent_path()) fs::create_directories(target.parent_path());
    fs::rename(tmp, target);
  } catch (...) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  }
}
}  // namespace

void generateSynthetic(const std::string& dir, const SyntheticOptions& o) {
  o.validate("synthetic: ");
  if (ownership(dir) == Ownership::Foreign)
    throw Error(dir +
                ": not empty and not a synthetic dataset (no synthetic.json): bench writes generated data only into an empty "
                "folder or one it generated itself; refusing to write into it");
  generateInPlace(dir, o);
}

void generateSyntheticIfNeeded(const std::string& dir, const SyntheticOptions& o) {
  o.validate("synthetic: ");
  switch (ownership(dir)) {
    case Ownership::Empty:
      generateInPlace(dir, o);
      return;
    case Ownership::Foreign:
      throw Error(dir +
                  ": not empty and not a synthetic dataset (no synthetic.json): bench writes generated data only into an "
                  "empty folder or one it generated itself; give the synthetic dataset another path");
    case Ownership::Ours:
      break;
  }
  const fs::path marker = fs::path(dir) / "synthetic.json";
  nlohmann::json made;
  try {
    made = readJsonFile(marker.string());
  } catch (const std::exception& e) {
    throw Error(marker.string() + ": unreadable generation marker (" + clip(e.what()) + "); remove the folder to generate it again");
  }
  if (made != o.toJson())
    throw Error(dir + ": holds a synthetic dataset made with other options (" + clip(made.dump(), 300) +
                "); another config's data is never regenerated: give this dataset another path");
}

std::string prepareDataset(const DatasetSpec& spec) {
  if (spec.type != "synthetic") return spec.path;
  generateSyntheticIfNeeded(spec.path, spec.synthetic);
  return spec.path;
}

}  // namespace bench
