// The only translation unit that includes ViSP (compile time, and ViSP's macros stay here).
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpConfig.h>
#include <visp3/core/vpException.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMath.h>
#include <visp3/core/vpPolygon3D.h>
#include <visp3/mbt/vpMbGenericTracker.h>

#include <cmath>
#include <cstring>
#include <map>

#include "src/tracker/model_tracker.h"
#include "src/util/error.h"

namespace bench {

namespace {

vpHomogeneousMatrix toVisp(const Pose& T) {
  vpHomogeneousMatrix M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) M[r][c] = T(r, c);
  return M;
}

Pose fromVisp(const vpHomogeneousMatrix& M) {
  Pose T = Pose::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = M[r][c];
  return T;
}

void toVispImage(const cv::Mat& gray, vpImage<unsigned char>& I) {
  if (gray.type() != CV_8UC1) throw Error("the model tracker needs 8-bit grey images");
  if (static_cast<int>(I.getHeight()) != gray.rows || static_cast<int>(I.getWidth()) != gray.cols)
    I.resize(static_cast<unsigned>(gray.rows), static_cast<unsigned>(gray.cols));
  for (int r = 0; r < gray.rows; ++r) std::memcpy(I[r], gray.ptr<unsigned char>(r), static_cast<std::size_t>(gray.cols));
}

}  // namespace

struct VispModelTracker::Impl {
  vpMbGenericTracker tracker;
  vpImage<unsigned char> I;
  Intrinsics K;
  ModelTrackerOptions o;
  std::vector<vpColVector> cloud;
  bool initialised = false;
  explicit Impl(int types) : tracker(1, types) {}
};

VispModelTracker::VispModelTracker(const std::string& model_file, const Pose& model_to_world, const Intrinsics& K, int width, int height,
                                   const ModelTrackerOptions& o) {
  o.validate();
  int types = 0;
  if (o.edges) types |= vpMbGenericTracker::EDGE_TRACKER;
#if defined(VISP_HAVE_MODULE_KLT) && defined(VISP_HAVE_OPENCV)
  if (o.klt) types |= vpMbGenericTracker::KLT_TRACKER;
#else
  if (o.klt) throw Error("this ViSP is built without KLT (OpenCV) support");
#endif
  if (o.depth) types |= vpMbGenericTracker::DEPTH_DENSE_TRACKER;
  impl_ = std::make_unique<Impl>(types);
  impl_->K = K;
  impl_->o = o;
  vpMbGenericTracker& t = impl_->tracker;
  try {
    if (!o.xml.empty()) t.loadConfigFile(o.xml, false);
    vpMe me;
    me.setMaskSize(static_cast<unsigned>(o.me_mask_size));
    me.setMaskNumber(static_cast<unsigned>(o.me_mask_number));
    me.setRange(static_cast<unsigned>(o.me_range));
    me.setThreshold(o.me_threshold);
    me.setMu1(o.me_mu1);
    me.setMu2(o.me_mu2);
    me.setSampleStep(o.me_sample_step);
    if (o.edges) t.setMovingEdge(me);
#if defined(VISP_HAVE_MODULE_KLT) && defined(VISP_HAVE_OPENCV)
    if (o.klt) {
      vpKltOpencv klt;
      klt.setMaxFeatures(o.klt_max_features);
      klt.setWindowSize(o.klt_window);
      klt.setQuality(o.klt_quality);
      klt.setMinDistance(o.klt_min_distance);
      klt.setHarrisFreeParameter(o.klt_harris);
      klt.setBlockSize(o.klt_block);
      klt.setPyramidLevels(o.klt_pyramid);
      t.setKltOpencv(klt);
      t.setKltMaskBorder(static_cast<unsigned>(o.klt_mask_border));
    }
#endif
    if (o.depth) t.setDepthDenseSamplingStep(static_cast<unsigned>(o.depth_step), static_cast<unsigned>(o.depth_step));
    t.setCameraParameters(vpCameraParameters(K.fx, K.fy, K.cx, K.cy));
    t.setAngleAppear(vpMath::rad(o.angle_appear_deg));
    t.setAngleDisappear(vpMath::rad(o.angle_disappear_deg));
    t.setNearClippingDistance(o.near);
    t.setFarClippingDistance(o.far);
    unsigned flags = vpPolygon3D::NEAR_CLIPPING | vpPolygon3D::FAR_CLIPPING;
    if (o.fov_clipping) flags |= vpPolygon3D::FOV_CLIPPING;
    t.setClipping(flags);
    t.setScanLineVisibilityTest(o.scanline);
    t.setProjectionErrorComputation(true);
    // The model is brought into the dataset's world frame, so the tracker's cMo is world-to-camera.
    t.loadModel(model_file, false, toVisp(model_to_world));
  } catch (const vpException& e) {
    throw Error(model_file + ": ViSP cannot set up the tracker: " + e.getStringMessage());
  }
  impl_->I.resize(static_cast<unsigned>(height), static_cast<unsigned>(width));
}

VispModelTracker::~VispModelTracker() = default;

void VispModelTracker::setPose(const cv::Mat& gray, const Pose& world_from_cam) {
  toVispImage(gray, impl_->I);
  const vpHomogeneousMatrix cMo = toVisp(inverseRigid(world_from_cam));
  try {
    // initFromPose the first time (builds the visible faces), setPose afterwards.
    if (!impl_->initialised)
      impl_->tracker.initFromPose(impl_->I, cMo);
    else
      impl_->tracker.setPose(impl_->I, cMo);
    impl_->initialised = true;
  } catch (const vpException&) {
    // A pose from which nothing of the model is visible is not an error: the next track() fails.
  }
}

ModelTrackResult VispModelTracker::track(const cv::Mat& gray, const cv::Mat& depth) {
  ModelTrackResult r;
  Impl& m = *impl_;
  try {
    toVispImage(gray, m.I);
    if (m.o.depth) {
      if (depth.empty() || depth.type() != CV_32F) throw Error("dense depth features need a depth image (CV_32F metres)");
      m.cloud.resize(static_cast<std::size_t>(depth.rows) * depth.cols);
      for (int v = 0; v < depth.rows; ++v)
        for (int u = 0; u < depth.cols; ++u) {
          const float z = depth.at<float>(v, u);
          vpColVector& p = m.cloud[static_cast<std::size_t>(v) * depth.cols + u];
          p.resize(3, false);
          const double zz = std::isfinite(z) && z > 0 ? z : 0.0;
          p[0] = (u - m.K.cx) / m.K.fx * zz;
          p[1] = (v - m.K.cy) / m.K.fy * zz;
          p[2] = zz;
        }
      std::map<std::string, const vpImage<unsigned char>*> images = {{"Camera", &m.I}};
      std::map<std::string, const std::vector<vpColVector>*> clouds = {{"Camera", &m.cloud}};
      std::map<std::string, unsigned> widths = {{"Camera", static_cast<unsigned>(depth.cols)}};
      std::map<std::string, unsigned> heights = {{"Camera", static_cast<unsigned>(depth.rows)}};
      m.tracker.track(images, clouds, widths, heights);
    } else {
      m.tracker.track(m.I);
    }
    vpHomogeneousMatrix cMo;
    m.tracker.getPose(cMo);
    r.world_from_cam = inverseRigid(fromVisp(cMo));
    r.projection_error_deg = m.tracker.getProjectionError();
    r.features = static_cast<int>(m.tracker.getNbFeaturesEdge() + m.tracker.getNbFeaturesKlt() + m.tracker.getNbFeaturesDepthDense());
    const vpColVector e = m.tracker.getError();
    double ss = 0;
    for (unsigned i = 0; i < e.getRows(); ++i) ss += e[i] * e[i];
    r.residual = e.getRows() > 0 ? std::sqrt(ss / e.getRows()) : 0.0;
    r.ok = r.world_from_cam.allFinite();
    if (!r.ok) r.failure = "the tracker returned a non-finite pose";
  } catch (const vpException& e) {
    r.ok = false;
    r.failure = "ViSP: " + e.getStringMessage();
  } catch (const std::exception& e) {
    r.ok = false;
    r.failure = e.what();
  }
  return r;
}

}  // namespace bench
