#include "pipelines/rgbd/map_fusion.h"

#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <stdexcept>

namespace bench {

KeyframeSamples sampleKeyframe(const cv::Mat& color, const cv::Mat& depth, const Intrinsics& K, const FusionOptions& o) {
  KeyframeSamples s;
  if (depth.empty()) return s;
  for (int y = 0; y < depth.rows; y += o.pixel_step)
    for (int x = 0; x < depth.cols; x += o.pixel_step) {
      const float z = depth.at<float>(y, x);
      if (!(z >= o.min_depth && z <= o.max_depth)) continue;
      s.points.push_back(backProjectF(K, x, y, z));
      const cv::Vec3b c = color.empty() ? cv::Vec3b(200, 200, 200) : color.at<cv::Vec3b>(std::min(y, color.rows - 1), std::min(x, color.cols - 1));
      s.colors.push_back({c[2], c[1], c[0]});
    }
  return s;
}

PointCloud fuseMap(const std::vector<KeyframeSamples>& keyframes, const std::vector<Pose>& c2w, const FusionOptions& o) {
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr all(new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::PointCloud<pcl::PointXYZRGB>::Ptr grid(new pcl::PointCloud<pcl::PointXYZRGB>);
  pcl::VoxelGrid<pcl::PointXYZRGB> vg;
  vg.setLeafSize(static_cast<float>(o.voxel), static_cast<float>(o.voxel), static_cast<float>(o.voxel));
  for (std::size_t k = 0; k < keyframes.size() && k < c2w.size(); ++k) {
    const Eigen::Matrix3f R = c2w[k].block<3, 3>(0, 0).cast<float>();
    const Eigen::Vector3f t = c2w[k].block<3, 1>(0, 3).cast<float>();
    for (std::size_t i = 0; i < keyframes[k].points.size(); ++i) {
      const Eigen::Vector3f p = R * keyframes[k].points[i] + t;
      pcl::PointXYZRGB q;
      q.x = p.x();
      q.y = p.y();
      q.z = p.z();
      q.r = keyframes[k].colors[i][0];
      q.g = keyframes[k].colors[i][1];
      q.b = keyframes[k].colors[i][2];
      all->push_back(q);
    }
    // Fuse as we go so memory stays bounded by the map, not by the number of keyframes.
    if (all->size() > 2000000 || k + 1 == keyframes.size()) {
      *all += *grid;
      vg.setInputCloud(all);
      vg.filter(*grid);
      all->clear();
    }
  }
  if (o.outlier_removal && grid->size() > static_cast<std::size_t>(o.sor_neighbours)) {
    pcl::StatisticalOutlierRemoval<pcl::PointXYZRGB> sor;
    sor.setInputCloud(grid);
    sor.setMeanK(o.sor_neighbours);
    sor.setStddevMulThresh(o.sor_stddev);
    pcl::PointCloud<pcl::PointXYZRGB>::Ptr clean(new pcl::PointCloud<pcl::PointXYZRGB>);
    sor.filter(*clean);
    grid = clean;
  }
  PointCloud out;
  out.points.reserve(grid->size());
  out.colors.reserve(grid->size());
  for (const auto& q : *grid) {
    out.points.emplace_back(q.x, q.y, q.z);
    out.colors.push_back({q.r, q.g, q.b});
  }
  return out;
}

}  // namespace bench
