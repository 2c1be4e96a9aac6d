# Quick start: the synthetic corridor (generated on first use, no download), the in-house SURF
# SfM baseline and COLMAP side by side on it. COLMAP is slow on 2 CPU cores, so the side-by-side
# cell uses every 3rd frame (corridor-s3); the baseline also runs on all 120 frames.
#   bench run configs/quickstart.yaml      ->  results/quickstart/summary.md
name: quickstart
output: results
repeats: 1
timeout: 900          # seconds per run

datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 120, width: 640, height: 480, seed: 1}
  - name: corridor-s3
    type: synthetic
    stride: 3
    synthetic: {frames: 120, width: 640, height: 480, seed: 1}

pipelines:
  - name: sfm
    type: sfm
    params: {pairs: sequential, window: 8, max_keypoints: 2000}
  - name: colmap
    type: colmap
    only: [corridor-s3]
    params: {matching: sequential, overlap: 5, quadratic_overlap: false, max_features: 2048}

evaluation:
  alignment: sim3
  association: evo
  max_diff: 0.01
  rpe: {delta: 1, unit: frames}
