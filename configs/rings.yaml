# The wide-baseline small-image scene of #42: an object on a turntable (bench synth --scene ring),
# N views of 640x480 on a circle around it, the kind of "sparse ring" set on which the baseline
# once registered 3 of 16 views where COLMAP registered 13. Textured, weakly textured, with fewer
# and more widely spaced views, and a second object (seed 2). The SURF SfM baseline with its
# defaults beside the measured default candidate and COLMAP, as scripts/bench-sfm.sh runs it
# (SETS=rings). Nothing to download.
name: rings
output: results
timeout: 3600

datasets:
  - name: ring              # 16 views, 22.5 deg apart
    type: synthetic
    synthetic: {scene: ring, seed: 1}
  - name: ring-weak         # weakly textured (contrast 0.5 against the other scenes' 0.9)
    type: synthetic
    synthetic: {scene: ring, seed: 1, ring_texture: 0.5}
  - name: ring-14           # 14 views, 25.7 deg apart
    type: synthetic
    synthetic: {scene: ring, seed: 1, frames: 14}
  - name: ring-s2           # another object and materials
    type: synthetic
    synthetic: {scene: ring, seed: 2}

pipelines:
  - name: sfm
    type: sfm
  # v8a + guided matching as weak track links (docs/pipelines.md, "One default for every scene kind").
  - name: sfm-guided
    type: sfm
    params: {max_keypoints: 12000, ratio: 0.8, mutual: true, verify_px: 4.0, min_inliers: 15, min_track_length: 3, octaves: 3,
             local_ba_iterations: 10, refine_keypoints: true, huber_px: 0.25, checks: 32, guided_matching: true, upsample: auto}
  - name: colmap
    type: colmap

evaluation:
  alignment: sim3
