#include "datasets/images.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "datasets/perturb_images.h"
#include "src/util/error.h"

namespace bench {

namespace {
// To the frame's size after `resize` (each image keeps its own size times the factor).
cv::Mat resized(const cv::Mat& m, const Dataset& d, std::size_t i, int interp) {
  if (d.resize == 1.0) return m;
  const Intrinsics& K = d.intrinsics(i);
  cv::Mat out;
  cv::resize(m, out, cv::Size(K.width, K.height), 0, 0, interp);
  return out;
}

// Undistorted to the pinhole camera K (resized images: the coefficients are in normalised
// coordinates, so they hold at any scale).
cv::Mat upright(cv::Mat m, const Dataset& d) {
  if (d.flip_vertical) cv::flip(m, m, 0);
  return m;
}

cv::Mat undistorted(const cv::Mat& m, const Dataset& d, std::size_t i) {
  if (d.distortion.empty()) return m;
  const Intrinsics& K = d.intrinsics(i);
  const cv::Matx33d k(K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1);
  cv::Mat out;
  cv::undistort(m, out, k, d.distortion);
  return out;
}

cv::Mat readVispBin(const std::string& path) {
  requireReadableFile(path, "depth file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fileError(path, 0, "cannot open depth file");
  std::uint32_t h = 0, w = 0;
  in.read(reinterpret_cast<char*>(&h), 4);
  in.read(reinterpret_cast<char*>(&w), 4);
  if (!in || h == 0 || w == 0 || h > 20000 || w > 20000) throw fileError(path, 0, "malformed ViSP depth header");
  cv::Mat raw(static_cast<int>(h), static_cast<int>(w), CV_16U);
  in.read(reinterpret_cast<char*>(raw.data), static_cast<std::streamsize>(raw.total() * 2));
  if (!in) throw fileError(path, 0, "truncated ViSP depth file");
  return raw;
}
}  // namespace

namespace {
// Frame i's image as imread reads it with `flags`, made upright, resized, undistorted and perturbed
// as the dataset says.
cv::Mat loadFrameImage(const Dataset& d, std::size_t i, int flags) {
  const std::string& p = d.frames.at(i).image;
  cv::Mat m = cv::imread(p, flags);
  if (m.empty()) throw fileError(p, 0, "missing or unreadable image");
  m = undistorted(resized(upright(m, d), d, i, cv::INTER_AREA), d, i);
  perturbImage(m, d.perturb, d.frames[i].id);
  return m;
}
}  // namespace

cv::Mat loadImage(const Dataset& d, std::size_t i) { return loadFrameImage(d, i, cv::IMREAD_COLOR); }

cv::Mat loadGray(const Dataset& d, std::size_t i) { return loadFrameImage(d, i, cv::IMREAD_GRAYSCALE); }

cv::Mat loadDepth(const Dataset& d, std::size_t i) {
  const Frame& f = d.frames.at(i);
  if (d.depth_format == DepthFormat::None || f.depth.empty()) return cv::Mat();
  cv::Mat raw;
  if (d.depth_format == DepthFormat::VispBin) {
    raw = readVispBin(f.depth);
  } else {
    raw = cv::imread(f.depth, cv::IMREAD_ANYDEPTH);
    if (raw.empty()) throw fileError(f.depth, 0, "missing or unreadable depth image");
    if (raw.depth() != CV_16U) throw fileError(f.depth, 0, "depth image is not 16-bit");
  }
  // Depth is used pixel by pixel with the colour image's intrinsics: another size means another
  // camera (or a registration this loader does not have), never something to stretch silently.
  const Intrinsics& K = d.intrinsics(i);
  if (std::lround(raw.cols * d.resize) != K.width || std::lround(raw.rows * d.resize) != K.height)
    throw fileError(f.depth, 0,
                    "depth image is " + std::to_string(raw.cols) + "x" + std::to_string(raw.rows) + " but the colour image is " +
                        std::to_string(static_cast<long>(std::lround(K.width / d.resize))) + "x" +
                        std::to_string(static_cast<long>(std::lround(K.height / d.resize))) +
                        ": depth must be registered to the colour camera, pixel for pixel");
  cv::Mat m;
  raw.convertTo(m, CV_32F, d.depth_scale);
  m.setTo(0.0f, raw == 65535);  // saturated readings (7-Scenes marks invalid depth so) are no reading
  m = resized(upright(m, d), d, i, cv::INTER_NEAREST);
  perturbDepth(m, d.perturb, f.id);
  return m;
}

}  // namespace bench
