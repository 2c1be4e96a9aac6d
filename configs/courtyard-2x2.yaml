# The courtyard (configs/courtyard.yaml) with the two halves of an SfM swapped between the
# baseline and COLMAP, to tell which half an accuracy gap is in (#18): the front end (features,
# matching, verification) and the mapper (registration, triangulation, bundle adjustment).
#                  front end   mapper
#   sfm            baseline    baseline
#   sfm-colmapfront COLMAP     baseline   (detector: colmap: COLMAP's database read by the baseline)
#   sfm-colmapmapper baseline  COLMAP     (mapper: colmap: a database of the baseline's matches)
#   colmap         COLMAP      COLMAP
# scripts/bench-sfm.sh runs it with SETS=courtyard-2x2 (REPEATS=3 for seeds 1-3). Measured
# 2026-12-18 (ATE mm, seeds 1-3): sfm 2.60 ± 0.29, sfm-colmapfront 1.24 ± 0.16, sfm-colmapmapper
# 2.17 ± 0.21, colmap 0.94 ± 0.06: most of the gap is the front end's (docs/pipelines.md); and
# sfm-colmapfeatures (COLMAP's SIFT, the baseline's matching and mapper) 1.28 ± 0.10: all of the
# front end's share is in the features.
name: courtyard-2x2
output: results
timeout: 3600

datasets:
  - name: courtyard
    type: synthetic
    synthetic: {scene: courtyard, seed: 1}

pipelines:
  - name: sfm
    type: sfm
    params: {pairs: exhaustive, max_keypoints: 12000, ratio: 0.75, verify_px: 3.0, octaves: 3, local_ba_iterations: 10}
  - name: sfm-colmapfront
    type: sfm
    params: {detector: colmap, pairs: exhaustive, max_keypoints: 8192, local_ba_iterations: 10}
  - name: sfm-colmapmapper
    type: sfm
    params: {mapper: colmap, pairs: exhaustive, max_keypoints: 12000, ratio: 0.75, verify_px: 3.0, octaves: 3}
  # COLMAP's keypoints and descriptors with the baseline's matching: the features' share apart from
  # the matching's (1.28 ± 0.10 mm, 2026-12-18).
  - name: sfm-colmapfeatures
    type: sfm
    params: {detector: colmap-features, pairs: exhaustive, max_keypoints: 8192, ratio: 0.75, verify_px: 3.0, local_ba_iterations: 10}
  - name: colmap
    type: colmap
    params: {matching: exhaustive}

evaluation:
  alignment: sim3
  association: evo
  rpe: {delta: 1, unit: frames}
