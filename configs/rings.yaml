# The wide-baseline small-image scene of #42: an object on a turntable (bench synth --scene ring),
# N views of 640x480 on a circle around it, the kind of "sparse ring" set on which the baseline
# once registered 3 of 16 views where COLMAP registered 13. Textured, weakly textured, with fewer
# and more widely spaced views, and a second object (seed 2). The SURF SfM baseline with its
# defaults (v9) beside its causes (without guided matching; the defaults before #42) and COLMAP, as scripts/bench-sfm.sh runs it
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
  # The default (v9 in docs/pipelines.md, "One default for every scene kind").
  - name: sfm
    type: sfm
  # The causes, one at a time: the default without guided matching (v8a: the wide baseline's
  # ratio test loses true matches), and the defaults before #42 (v0, rev f07ad55).
  - name: sfm-unguided
    type: sfm
    params: {guided_matching: false}
  - name: sfm-v0
    type: sfm
    params: {max_keypoints: 4000, octaves: 4, upsample: "off", checks: 64, verify_px: 1.0, min_inliers: 30, guided_matching: false,
             refine_keypoints: false, min_track_length: 2, local_ba_iterations: 50, huber_px: 1.0}
  - name: colmap
    type: colmap

evaluation:
  alignment: sim3
