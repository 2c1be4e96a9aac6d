# The numerics of src/core (no I/O), listed once: the bench_core library and the fuzz build
# (tests/fuzz, its own clang build) both take them from here.
set(BENCH_CORE_SOURCES
  src/core/geometry.cc
  src/core/camera.cc
  src/core/trajectory.cc
  src/core/sync.cc
  src/core/stats.cc
  src/core/metrics.cc
  src/core/evaluate.cc
  src/core/evaluate_steps.cc
  src/core/orientation.cc
  src/core/robust_alignment.cc
  src/core/time_offset.cc
  src/core/pose_auc.cc
  src/core/completeness.cc
  src/core/alignment_support.cc
  src/core/noise_model.cc
)
