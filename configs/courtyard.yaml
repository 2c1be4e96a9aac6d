# The loop-heavy scene of #18: the synthetic courtyard (bench synth --scene courtyard), 30 views
# of 1920x1280 on one loop inside a yard of windowed facades, the last views seeing the wall the
# first saw, so an incremental SfM must close the loop. The SURF SfM baseline beside COLMAP
# (exhaustive matching), as scripts/bench-sfm.sh runs it. Nothing to download.
name: courtyard
output: results
timeout: 3600

datasets:
  - name: courtyard
    type: synthetic
    synthetic: {scene: courtyard, seed: 1}

pipelines:
  - name: sfm
    type: sfm
    # The Strecha settings (configs/strecha.yaml): images of the same size and kind.
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.75, verify_px: 3.0, octaves: 3, local_ba_iterations: 10}
  # The most accurate variant of the baseline measured so far (docs/pipelines.md): COLMAP-like
  # matching, tracks of three images or more, keypoints aligned by their pixels, and a bundle
  # adjustment whose robust loss turns linear at 0.25 px instead of 1 (the aligned keypoints lie
  # 0.14 px from the truth, median, against 0.43 as detected: at 1 px the loss treated a wrong
  # observation as noise). Not the default: on the Strecha sets this setting costs Herz-Jesus
  # 0.35 mm and entry-P10 0.7 mm against their own (configs/strecha.yaml, docs/pipelines.md).
  - name: sfm-aligned
    type: sfm
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.8, mutual: true, verify_px: 4.0, min_inliers: 15, min_track_length: 3,
             octaves: 3, local_ba_iterations: 10, refine_keypoints: true, huber_px: 0.25}
  # The same with FLANN visiting 32 leaves per query instead of 64: the matching 50 -> 30 s a run for
  # 0.13 mm (docs/pipelines.md), within a quarter of COLMAP's time.
  - name: sfm-aligned-fast
    type: sfm
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.8, mutual: true, verify_px: 4.0, min_inliers: 15, min_track_length: 3,
             octaves: 3, local_ba_iterations: 10, refine_keypoints: true, huber_px: 0.25, checks: 32}
  - name: colmap
    type: colmap
    params: {matching: exhaustive}

evaluation:
  alignment: sim3
  association: evo     # frame i carries stamp i: estimates match their frames exactly
  rpe: {delta: 1, unit: frames}
