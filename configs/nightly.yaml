# The full matrix, every pipeline on every dataset, with repeats. The real datasets are named by
# catalogue entry (datasets/catalog.yaml): scripts/nightly.sh fetches them (bench data fetch
# --config; a clean runner downloads them once and caches them, this machine reads ../shared as
# a mirror), runs the matrix and gates it against results/baseline/summary.json.
name: nightly
output: results
repeats: 2
timeout: 3600

datasets:
  - name: corridor
    type: synthetic
  - name: corridor-s3
    type: synthetic
    stride: 3
  - name: castle-simu
    type: castle
  - name: fountain-P11
    source: strecha/fountain-P11
  - name: Herz-Jesus-P8
    source: strecha/Herz-Jesus-P8
  - name: entry-P10
    source: strecha/entry-P10
  # The first 600 frames (all that ../shared holds; the published archive has 1000).
  - name: 7scenes-redkitchen
    source: 7scenes/redkitchen-demo
    frames: [0, 599]
  - name: 7scenes-stride4
    source: 7scenes/redkitchen-demo
    frames: [0, 599]
    stride: 4

pipelines:
  - name: sfm
    type: sfm
    only: [corridor, corridor-s3, castle-simu, fountain-P11, Herz-Jesus-P8, entry-P10, 7scenes-stride4]
    params: {max_keypoints: 6000}
  - name: rgbd
    type: rgbd
    only: [corridor, corridor-s3, castle-simu, 7scenes-redkitchen, 7scenes-stride4]
  - name: open3d   # the RGB-D peer: Open3D 0.16, frame-to-frame hybrid odometry, its TSDF cloud
    type: open3d
    only: [corridor, 7scenes-redkitchen]
  - name: colmap
    type: colmap
    reuse: true   # COLMAP's verification is not deterministic: its recorded runs are reused while nothing they depend on changes
    only: [corridor-s3, castle-simu, fountain-P11, Herz-Jesus-P8, entry-P10, 7scenes-stride4]
    params: {matching: sequential, overlap: 8, max_features: 4096}
  # The model-aided tracker (configs/tracker.yaml has the three modes side by side).
  - name: tracker-model-only
    type: tracker
    only: [castle-simu]
    params: {mode: model-only}
  - name: tracker-model+vo
    type: tracker
    only: [castle-simu]
    params: {mode: model+vo}
  - name: tracker-model+vo-kd
    type: tracker
    only: [corridor]
    params: {mode: model+vo, features: edge+klt+depth, max_jump: 0.02}

evaluation:
  alignment: sim3
  association: evo
  max_diff: 0.01
  rpe: {delta: 1, unit: frames}
