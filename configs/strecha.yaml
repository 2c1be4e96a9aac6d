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
    # Measured over 4 seeds at full resolution (the seed-to-seed spread matters, see the issue):
    # 12000 keypoints, ratio 0.75 and a 3 px verification threshold give HJ 3.73, entry 6.58,
    # fountain 2.76 mm, against 4.78 / 7.65 / 2.6 with 6000, 0.8 and 1 px; the looser threshold
    # keeps the true matches of coarse-scale keypoints and makes the result far less seed-dependent.
    # Three octaves instead of four (blobs up to scale 10, filters up to 99 px, not 20 and 195 px):
    # the cap is filled with finer, better-localised keypoints: entry 6.0 ± 0.2, HJ 3.4 ± 0.3,
    # fountain 2.6 ± 0.1 mm against 6.6 ± 0.4, 3.6 ± 0.3, 2.8 ± 0.2 with four (two octaves: entry
    # 7.1, too few matches). Local adjustments stop after 10 iterations (the global ones after 50):
    # the same accuracy, a third less adjustment time.
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.75, verify_px: 3.0, octaves: 3, local_ba_iterations: 10}
  # The courtyard's most accurate variant (configs/courtyard.yaml), beside: on these real images
  # its alignment and its smaller loss scale cost entry-P10 and Herz-Jesus (docs/pipelines.md).
  - name: sfm-aligned
    type: sfm
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.8, mutual: true, verify_px: 4.0, min_inliers: 15, min_track_length: 3,
             octaves: 3, local_ba_iterations: 10, refine_keypoints: true, huber_px: 0.25}
  - name: colmap
    type: colmap
    params: {matching: exhaustive}

evaluation:
  alignment: sim3
  association: evo     # frame i carries stamp i: estimates match their frames exactly
  rpe: {delta: 1, unit: frames}
