# The RGB-D variant beside COLMAP (monocular, sequential matching) on the 600 7-Scenes frames in
# ../shared/datasets and on the synthetic corridor. COLMAP takes over an hour on the full 600
# frames on 2 cores (see ../shared/datasets/README.md): it runs on every 4th frame (the
# 7scenes-stride4 entry), beside the RGB-D variant on the same 150 frames and on all 600.
name: rgbd
output: results
timeout: 7200

datasets:
  - name: corridor
    type: synthetic
  - name: 7scenes-redkitchen
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
  - name: 7scenes-stride4
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
    stride: 4

pipelines:
  - name: rgbd            # the default: K = 10 previous keyframes and 3 random earlier ones
    type: rgbd
  - name: rgbd-k0         # no loop closures: frame-to-frame odometry only
    type: rgbd
    params: {loop_k: 0, random_loops: 0}
  - name: rgbd-k10        # the paper's experiment: the previous 10 (key)frames only
    type: rgbd
    params: {loop_k: 10, random_loops: 0}
  - name: colmap
    type: colmap
    only: [corridor, 7scenes-stride4]
    params: {matching: sequential, overlap: 10, max_features: 4096}

evaluation:
  alignment: sim3
  association: evo
  max_diff: 0.01
  rpe: {delta: 1, unit: frames}
