#include "src/rgbd/pose_graph.h"

#include <ceres/ceres.h>

namespace bench {
namespace {

struct RelativePoseError {
  RelativePoseError(const Pose& meas, double sqrt_w, double rot_w)
      : q_meas(Mat3(meas.block<3, 3>(0, 0))), t_meas(meas.block<3, 1>(0, 3)), sw(sqrt_w), rw(rot_w) {}
  template <typename T>
  bool operator()(const T* qa, const T* ta, const T* qb, const T* tb, T* res) const {
    Eigen::Map<const Eigen::Quaternion<T>> Qa(qa), Qb(qb);
    Eigen::Map<const Eigen::Matrix<T, 3, 1>> Ta(ta), Tb(tb);
    const Eigen::Quaternion<T> q_ab = Qa.conjugate() * Qb;
    const Eigen::Matrix<T, 3, 1> t_ab = Qa.conjugate() * (Tb - Ta);
    const Eigen::Quaternion<T> dq = q_meas.template cast<T>().conjugate() * q_ab;
    const Eigen::Matrix<T, 3, 1> dt = t_ab - t_meas.template cast<T>();
    for (int i = 0; i < 3; ++i) {
      res[i] = T(sw) * dt[i];
      res[3 + i] = T(sw * rw) * T(2.0) * dq.vec()[i];
    }
    return true;
  }
  Eigen::Quaterniond q_meas;
  Vec3 t_meas;
  double sw, rw;
};

}  // namespace

double optimisePoseGraph(std::vector<Pose>& poses, const std::vector<PoseEdge>& edges, const std::vector<int>& fixed, const PoseGraphOptions& o) {
  const std::size_t n = poses.size();
  std::vector<Eigen::Quaterniond> q(n);
  std::vector<Vec3> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = Eigen::Quaterniond(Mat3(poses[i].block<3, 3>(0, 0))).normalized();
    t[i] = poses[i].block<3, 1>(0, 3);
  }
  ceres::Problem problem;
  std::vector<char> used(n, 0);
  for (const PoseEdge& e : edges) {
    if (e.from < 0 || e.to < 0 || static_cast<std::size_t>(e.from) >= n || static_cast<std::size_t>(e.to) >= n) continue;
    auto* cost = new ceres::AutoDiffCostFunction<RelativePoseError, 6, 4, 3, 4, 3>(
        new RelativePoseError(e.T_from_to, std::sqrt(std::max(e.weight, 1e-6)), o.rotation_weight));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(o.huber), q[static_cast<std::size_t>(e.from)].coeffs().data(),
                             t[static_cast<std::size_t>(e.from)].data(), q[static_cast<std::size_t>(e.to)].coeffs().data(),
                             t[static_cast<std::size_t>(e.to)].data());
    used[static_cast<std::size_t>(e.from)] = used[static_cast<std::size_t>(e.to)] = 1;
  }
  if (edges.empty()) return 0;
  for (std::size_t i = 0; i < n; ++i)
    if (used[i]) problem.SetManifold(q[i].coeffs().data(), new ceres::EigenQuaternionManifold);
  std::vector<int> fx = fixed.empty() ? std::vector<int>{0} : fixed;
  for (int f : fx)
    if (f >= 0 && static_cast<std::size_t>(f) < n && used[static_cast<std::size_t>(f)]) {
      problem.SetParameterBlockConstant(q[static_cast<std::size_t>(f)].coeffs().data());
      problem.SetParameterBlockConstant(t[static_cast<std::size_t>(f)].data());
    }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  so.max_num_iterations = o.max_iterations;
  so.num_threads = std::max(1, o.threads);
  so.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  for (std::size_t i = 0; i < n; ++i)
    if (used[i]) poses[i] = makePose(q[i].normalized().toRotationMatrix(), t[i]);
  return summary.final_cost;
}

}  // namespace bench
