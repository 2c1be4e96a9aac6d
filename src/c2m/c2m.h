#pragma once
// Cloud-to-mesh (C2M) distances, as CloudCompare's C2M tool defines them: for every point of a
// cloud, the exact distance to the nearest triangle of the reference mesh, signed by the side of
// the mesh the point is on (positive in front): by the angle-weighted pseudo-normal of the
// closest feature where the surface is closed around it (pseudo_normals.h; right at edges and
// corners too), else by the nearest triangle's normal (CloudCompare's rule, `face`); and the
// statistics of the model-aided tracking
// paper's Table 1 (share of points within each maximum distance, mean and std of their
// distances), plus rmse, median, percentiles and a histogram. Numerics only.
#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "src/c2m/aabb_tree.h"
#include "src/c2m/pseudo_normals.h"

namespace bench {

enum class C2MSign { PseudoNormal, Face };
C2MSign parseC2MSign(const std::string& s);  // pseudonormal | face; throws std::invalid_argument
const char* toString(C2MSign s);

struct C2MOptions {
  bool signed_distance = true;
  C2MSign sign = C2MSign::PseudoNormal;
  double max_distance = std::numeric_limits<double>::infinity();  // search cap: farther points get NaN
  int threads = 0;
  std::size_t chunk_points = std::size_t{1} << 20;                    // measured at a time (16 bytes of working memory each)
  std::function<void(std::size_t done, std::size_t total)> progress;  // after each chunk, on the calling thread
  void validate() const;
};

// The reference mesh made ready for queries: its tree and, for C2MSign::PseudoNormal, its
// pseudo-normals (built at the same time, on two threads; `meanwhile`, when given, runs on
// whichever of the two is done first).
struct C2MReference {
  C2MReference(const std::vector<Eigen::Vector3d>& vertices, const std::vector<std::array<int, 3>>& triangles, bool pseudo_normals,
               const std::function<void()>& meanwhile = {});
  std::optional<PseudoNormals> normals;  // declared first: the tree's construction fills it in
  AabbTree tree;
};

// One value per point: signed (or unsigned) distance, NaN for NaN points and points beyond the cap.
// `normals`: the mesh's pseudo-normals, needed for signed distances with C2MSign::PseudoNormal.
std::vector<float> cloudToMeshDistances(const std::vector<Eigen::Vector3f>& points, const AabbTree& tree, const C2MOptions& o,
                                        const PseudoNormals* normals = nullptr);

// One cloud against one mesh from scratch: the mesh made ready (as C2MReference, pseudo-normals
// when o signs by them) while the cloud's first chunk is put in order on the other thread; then
// the distances, as cloudToMeshDistances.
struct C2MResult {
  C2MReference reference;  // its tree and pseudo-normals, for what a report says about the mesh
  std::vector<float> distances;
};
C2MResult cloudToMesh(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3d>& vertices,
                      const std::vector<std::array<int, 3>>& triangles, const C2MOptions& o);

struct C2MThresholdStats {
  double threshold = 0, share = 0, mean = 0, std = 0;  // of |d| among the points within
  std::size_t count = 0;
};

struct C2MStats {
  std::size_t points = 0, measured = 0, invalid = 0;  // invalid: NaN points or beyond the cap
  std::vector<C2MThresholdStats> within;
  double mean_abs = 0, mean_signed = 0, std_abs = 0, rmse = 0, median_abs = 0, p90 = 0, p95 = 0, p99 = 0, max_abs = 0;
  std::vector<double> histogram_edges;  // of |d|, bins + 1 edges
  std::vector<std::size_t> histogram;
};

C2MStats c2mStatistics(const std::vector<float>& distances, const std::vector<double>& thresholds = {0.1, 0.2, 0.5, 1.0}, int bins = 50);

}  // namespace bench
