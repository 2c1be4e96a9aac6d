#include "src/io/evaluate_files.h"

#include <exception>
#include <stdexcept>
#include <thread>

#include "src/io/trajectory_io.h"
#include "src/util/error.h"

namespace bench {

FilesEvaluation evaluateFiles(const TrajectoryFile& gt_file, const TrajectoryFile& est_file, const std::function<void(EvalOptions&)>& configure) {
  // The two files are read at the same time (long trajectories: parsing is a third of the time);
  // an error in the ground truth is reported before one in the estimate, as when read in turn.
  Trajectory gt, est;
  std::exception_ptr gt_error, est_error;
  std::thread gt_reader([&] {
    try {
      gt = readTrajectory(gt_file.path, parseTrajectoryFormat(gt_file.format), gt_file.times);
    } catch (...) {
      gt_error = std::current_exception();
    }
  });
  try {
    est = readTrajectory(est_file.path, parseTrajectoryFormat(est_file.format), est_file.times);
  } catch (...) {
    est_error = std::current_exception();
  }
  gt_reader.join();
  if (gt_error) std::rethrow_exception(gt_error);
  if (est_error) std::rethrow_exception(est_error);
  FilesEvaluation out;
  for (const auto* t : {&gt, &est}) {
    const std::size_t dup = countDuplicateStamps(*t);
    if (dup)
      out.warnings.push_back((t == &gt ? gt_file.path : est_file.path) + " has " + std::to_string(dup) +
                             " repeated timestamps (kept, as the reference evaluator does)");
  }
  // Without stamps on both sides, poses are matched by index.
  if (!(gt.hasStamps() && est.hasStamps())) out.options.association = AssociationMode::Index;
  if (configure) configure(out.options);
  try {
    out.result = evaluate(gt, est, out.options);
  } catch (const std::invalid_argument& e) {
    throw Error(std::string(e.what()) + " (ground truth " + gt_file.path + ", estimate " + est_file.path + ")");
  }
  return out;
}

}  // namespace bench
