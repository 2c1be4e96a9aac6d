# The RGB-D variant (with and without its keyframe bundle adjustment, and without loop closures)
# beside its RGB-D peer Open3D (frame-to-frame odometry), the monocular SfM baseline and COLMAP
# (monocular, sequential matching), on the 600
# 7-Scenes frames in ../shared/datasets (the RGB-D pipelines on all 600, everything on each half
# of 300: settings are chosen on one half and reported on the other), on the synthetic room (Kinect depth, loops) and on the
# synthetic corridor, noise-free, with depth noise and with depth not registered to colour (and the
# offset estimated from the data). scripts/bench-rgbd.sh runs it (SKIP_SFM / SKIP_COLMAP / SKIP_OPEN3D leave those out, REPEATS=N).
# COLMAP takes over an hour on the full 600 frames on 2 cores (see ../shared/datasets/README.md):
# it runs on every 4th frame (the 7scenes-stride4 entry), beside the others on the same 150 frames.
name: rgbd
output: results
timeout: 7200

datasets:
  - name: corridor
    type: synthetic
  - name: corridor-dn     # depth noise 5 mm at 1 m, growing with depth squared
    type: synthetic
    synthetic: {depth_noise: 0.005}
  - name: corridor-off    # depth from a camera 2.5 cm right of the colour one, not registered (as a Kinect's)
    type: synthetic
    synthetic: {depth_offset_x: 0.025}
  - name: corridor-offdn  # the same with depth noise 5 mm at 1 m
    type: synthetic
    synthetic: {depth_offset_x: 0.025, depth_noise: 0.005}
  - name: room            # the synthetic room: 600 frames of a hand-held walk around it twice, Kinect depth from an IR camera 2.5 cm right (exact ground truth)
    type: synthetic
    synthetic: {scene: room}
  - name: 7scenes-redkitchen
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
  - name: 7scenes-a       # the halves (#46): settings chosen on one are reported on the other, both ways round
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
    frames: [0, 299]
  - name: 7scenes-b
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
    frames: [300, 599]
  - name: 7scenes-stride4
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
    stride: 4

pipelines:
  - name: rgbd            # the default: each motion aligned with both frames' depth, K = 10 previous keyframes and 3 random earlier ones, keyframe BA
    type: rgbd
  - name: rgbd-noalign    # the same without the motion's depth alignment (keypoints' PnP only)
    type: rgbd
    params: {depth_align: false}
  - name: rgbd-noba       # the same without the keyframe bundle adjustment (pose graph only)
    type: rgbd
    params: {keyframe_ba: false}
  - name: rgbd-k0         # no loop closures: frame-to-frame odometry only (and the keyframe BA)
    type: rgbd
    params: {loop_k: 0, random_loops: 0}
  - name: rgbd-k10        # the paper's experiment: the previous 10 (key)frames only
    type: rgbd
    params: {loop_k: 10, random_loops: 0}
  - name: rgbd-offset     # the depth camera's offset estimated from the data, then the run with depth registered
    type: rgbd
    only: [corridor-off, corridor-offdn, room, 7scenes-redkitchen]
    params: {estimate_depth_offset: true}
  - name: open3d          # the RGB-D peer: Open3D 0.16's hybrid RGB-D odometry, frame to frame, and its TSDF cloud (no loops)
    type: open3d
    only: [corridor, corridor-dn, room, 7scenes-redkitchen, 7scenes-a, 7scenes-b]
  - name: sfm             # the monocular baseline on the same frames (300 frames: about 5 min; the room's 600: about 15)
    type: sfm
    only: [corridor, room, 7scenes-a, 7scenes-b, 7scenes-stride4]
    params: {max_keypoints: 6000}
  - name: colmap
    type: colmap
    only: [corridor, 7scenes-stride4]
    params: {matching: sequential, overlap: 10, max_features: 4096}

evaluation:
  alignment: sim3
  association: evo
  max_diff: 0.01
  rpe: {delta: 1, unit: frames}
