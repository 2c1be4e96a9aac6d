# The three Strecha multi-view sets in ../shared/datasets (LiDAR ground-truth cameras): the
# in-house SURF SfM baseline beside COLMAP (exhaustive matching), both at full resolution, as the
# reference figures in the datasets' README.
# Set BENCH_SHARED_DIR when ../shared is elsewhere.
name: strecha
output: results
timeout: 3600

datasets:
  - name: fountain-P11
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/fountain-P11
  - name: Herz-Jesus-P8
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/Herz-Jesus-P8
  - name: entry-P10
    type: strecha
    path: ${BENCH_SHARED_DIR:-../shared}/datasets/strecha/entry-P10

pipelines:
  - name: sfm
    type: sfm
    # 9000 keypoints and ratio 0.75: ATE mean over 8 seeds HJ 4.28 / entry 7.09 mm, against
    # 4.78 / 7.65 with 6000 and 0.8 (the seed-to-seed spread is 0.5 / 1.3 mm); fountain the same.
    params: {pairs: exhaustive, max_keypoints: 9000, ratio: 0.75}
  - name: colmap
    type: colmap
    params: {matching: exhaustive}

evaluation:
  alignment: sim3
  association: evo     # frame i carries stamp i: estimates match their frames exactly
  rpe: {delta: 1, unit: frames}
