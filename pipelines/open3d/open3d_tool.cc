// bench-open3d: Open3D's RGB-D odometry and TSDF fusion (Debian's libopen3d-dev 0.16), as the
// open3d pipeline (open3d_pipeline.cc) runs it: its own executable, so that the Open3D library
// and its GL dependencies are loaded by this process only, never by bench or bench-full.
//
//   bench-open3d JOB.json
//
// JOB.json (written by the pipeline): intrinsic {width, height, fx, fy, cx, cy}, depth_per_metre,
// frames [{stamp, color, depth}], options (open3d_pipeline.h), threads, and the outputs
// trajectory (TUM), cloud (PLY) and report (JSON: the frames whose odometry failed, times).
// Each frame's motion is estimated from the frame before it (frame to frame, as Open3D's
// make_fragments step); a failed estimate keeps the frame at the previous pose (Open3D's own
// fallback, the identity motion) and is listed in the report. Exit 0, or 1 with a message.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <open3d/Open3DConfig.h>
#include <open3d/camera/PinholeCameraIntrinsic.h>
#include <open3d/geometry/Image.h>
#include <open3d/geometry/PointCloud.h>
#include <open3d/geometry/RGBDImage.h>
#include <open3d/io/ImageIO.h>
#include <open3d/io/PointCloudIO.h>
#include <open3d/pipelines/integration/ScalableTSDFVolume.h>
#include <open3d/pipelines/odometry/Odometry.h>
#include <open3d/pipelines/registration/Registration.h>
#include <open3d/pipelines/registration/TransformationEstimation.h>
#include <open3d/utility/Logging.h>
#include <stdexcept>
#include <string>
#include <vector>

namespace {
using open3d::geometry::Image;
using open3d::geometry::RGBDImage;

double seconds() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

std::shared_ptr<Image> readImage(const std::string& path) {
  auto img = std::make_shared<Image>();
  if (!open3d::io::ReadImage(path, *img) || img->IsEmpty()) throw std::runtime_error(path + ": Open3D cannot read the image");
  return img;
}

struct Job {
  open3d::camera::PinholeCameraIntrinsic K;
  double depth_per_metre = 1000;
  std::vector<double> stamps;
  std::vector<std::string> color, depth;
  nlohmann::json o;
};

std::shared_ptr<RGBDImage> rgbd(const Job& job, std::size_t i, bool intensity) {
  const auto c = readImage(job.color[i]);
  const auto d = readImage(job.depth[i]);
  if (d->num_of_channels_ != 1 || (d->bytes_per_channel_ != 2 && d->bytes_per_channel_ != 4))
    throw std::runtime_error(job.depth[i] + ": not a one-channel 16-bit depth image");
  return RGBDImage::CreateFromColorAndDepth(*c, *d, job.depth_per_metre, job.o.at("depth_max").get<double>(), intensity);
}

// Point-to-plane ICP between the two frames' clouds (the `icp` odometry).
std::tuple<bool, Eigen::Matrix4d> icp(const RGBDImage& source, const RGBDImage& target, const Job& job, const Eigen::Matrix4d& init) {
  const double voxel = job.o.at("icp_voxel").get<double>(), dist = job.o.at("icp_distance").get<double>();
  auto cloud = [&](const RGBDImage& im) {
    auto pc =
        open3d::geometry::PointCloud::CreateFromDepthImage(im.depth_, job.K, Eigen::Matrix4d::Identity(), 1.0, job.o.at("depth_max").get<double>());
    pc = pc->VoxelDownSample(voxel);
    pc->EstimateNormals(open3d::geometry::KDTreeSearchParamHybrid(2.5 * voxel, 30));
    return pc;
  };
  const auto s = cloud(source), t = cloud(target);
  if (s->points_.size() < 50 || t->points_.size() < 50) return {false, Eigen::Matrix4d::Identity()};
  const auto r =
      open3d::pipelines::registration::RegistrationICP(*s, *t, dist, init, open3d::pipelines::registration::TransformationEstimationPointToPlane(),
                                                       open3d::pipelines::registration::ICPConvergenceCriteria(1e-6, 1e-6, 30));
  return {r.fitness_ > 0.3, r.transformation_};
}

int run(const std::string& job_file) {
  std::ifstream in(job_file);
  if (!in) throw std::runtime_error(job_file + ": cannot open");
  const nlohmann::json j = nlohmann::json::parse(in);
  Job job;
  const nlohmann::json& k = j.at("intrinsic");
  job.K.SetIntrinsics(k.at("width"), k.at("height"), k.at("fx"), k.at("fy"), k.at("cx"), k.at("cy"));
  job.depth_per_metre = j.at("depth_per_metre");
  for (const auto& f : j.at("frames")) {
    job.stamps.push_back(f.at("stamp"));
    job.color.push_back(f.at("color"));
    job.depth.push_back(f.at("depth"));
  }
  job.o = j.at("options");
  const int threads = j.value("threads", 1);
  omp_set_num_threads(std::max(1, threads));
  open3d::utility::SetVerbosityLevel(open3d::utility::VerbosityLevel::Error);
  const std::string mode = job.o.at("odometry");
  open3d::pipelines::odometry::OdometryOption opt(job.o.at("iterations").get<std::vector<int>>(), job.o.at("depth_diff_max").get<double>(),
                                                  job.o.at("depth_min").get<double>(), job.o.at("depth_max").get<double>());
  const std::size_t n = job.stamps.size();
  std::vector<Eigen::Matrix4d> pose(n, Eigen::Matrix4d::Identity());  // camera to world (world: the first frame)
  std::vector<std::size_t> failed;
  double t0 = seconds();
  std::shared_ptr<RGBDImage> prev = rgbd(job, 0, true);
  Eigen::Matrix4d motion = Eigen::Matrix4d::Identity();  // previous frame to this one (camera coordinates)
  for (std::size_t i = 1; i < n; ++i) {
    const std::shared_ptr<RGBDImage> cur = rgbd(job, i, true);
    bool ok = false;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();  // points of the previous frame into this frame
    if (mode == "icp") {
      std::tie(ok, T) = icp(*prev, *cur, job, Eigen::Matrix4d::Identity());
    } else {
      const open3d::pipelines::odometry::RGBDOdometryJacobianFromHybridTerm hybrid;
      const open3d::pipelines::odometry::RGBDOdometryJacobianFromColorTerm color;
      const open3d::pipelines::odometry::RGBDOdometryJacobian& jac =
          mode == "color" ? static_cast<const open3d::pipelines::odometry::RGBDOdometryJacobian&>(color) : hybrid;
      Eigen::Matrix6d info;
      std::tie(ok, T, info) = open3d::pipelines::odometry::ComputeRGBDOdometry(*prev, *cur, job.K, Eigen::Matrix4d::Identity(), jac, opt);
    }
    if (!ok) {
      failed.push_back(i);
      T = Eigen::Matrix4d::Identity();
    }
    motion = T;
    pose[i] = pose[i - 1] * motion.inverse();
    prev = cur;
  }
  const double odometry_s = seconds() - t0;

  FILE* f = std::fopen(j.at("trajectory").get<std::string>().c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + j.at("trajectory").get<std::string>());
  std::fprintf(f, "# timestamp tx ty tz qx qy qz qw (Open3D %s odometry, frame to frame)\n", mode.c_str());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3d R = pose[i].block<3, 3>(0, 0);
    const Eigen::Quaterniond q(R);
    std::fprintf(f, "%.9f %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", job.stamps[i], pose[i](0, 3), pose[i](1, 3), pose[i](2, 3), q.x(), q.y(), q.z(),
                 q.w());
  }
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + j.at("trajectory").get<std::string>());

  double fusion_s = 0;
  std::size_t cloud_points = 0;
  if (job.o.at("fuse").get<bool>()) {
    t0 = seconds();
    open3d::pipelines::integration::ScalableTSDFVolume volume(job.o.at("voxel").get<double>(), job.o.at("sdf_trunc").get<double>(),
                                                              open3d::pipelines::integration::TSDFVolumeColorType::RGB8);
    const std::size_t every = std::max(1, job.o.at("fuse_every").get<int>());
    for (std::size_t i = 0; i < n; i += every) volume.Integrate(*rgbd(job, i, false), job.K, pose[i].inverse());
    const auto cloud = volume.ExtractPointCloud();
    cloud_points = cloud->points_.size();
    open3d::io::WritePointCloudOption wo;
    wo.write_ascii = open3d::io::WritePointCloudOption::IsAscii::Binary;
    if (cloud_points > 0 && !open3d::io::WritePointCloud(j.at("cloud").get<std::string>(), *cloud, wo))
      throw std::runtime_error("cannot write the cloud " + j.at("cloud").get<std::string>());
    fusion_s = seconds() - t0;
  }
  std::ofstream rep(j.at("report").get<std::string>());
  rep << nlohmann::json{{"frames", n}, {"failed", failed}, {"odometry_s", odometry_s}, {"fusion_s", fusion_s}, {"cloud_points", cloud_points}}.dump(2)
      << "\n";
  return rep ? 0 : 1;
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::string(argv[1]) == "--version") {
    std::printf("%d.%d.%d\n", OPEN3D_VERSION_MAJOR, OPEN3D_VERSION_MINOR, OPEN3D_VERSION_PATCH);
    return 0;
  }
  if (argc != 2) {
    std::fprintf(stderr, "usage: bench-open3d JOB.json (run by the open3d pipeline)\n");
    return 2;
  }
  try {
    return run(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench-open3d: %s\n", e.what());
    return 1;
  }
}
