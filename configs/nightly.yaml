# The full matrix, every pipeline on every dataset available on this machine, with repeats.
# scripts/nightly.sh runs it and gates it against results/baseline/summary.json.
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
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/fountain-P11
  - name: Herz-Jesus-P8
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/Herz-Jesus-P8
  - name: entry-P10
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/entry-P10
  - name: 7scenes-redkitchen
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
  - name: 7scenes-stride4
    type: 7scenes
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/7scenes-redkitchen
    stride: 4

pipelines:
  - name: sfm
    type: sfm
    only: [corridor, corridor-s3, castle-simu, fountain-P11, Herz-Jesus-P8, entry-P10, 7scenes-stride4]
    params: {max_keypoints: 6000}
  - name: rgbd
    type: rgbd
    only: [corridor, corridor-s3, castle-simu, 7scenes-redkitchen, 7scenes-stride4]
  - name: colmap
    type: colmap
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
