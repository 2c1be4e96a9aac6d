# Quick start: the mission in miniature, nothing to download. The four pipelines side by side —
# the in-house SURF + FLANN SfM baseline, its RGB-D variant, COLMAP and the model-aided tracker
# (model-only and model+vo) — on data every Debian 12 machine has after scripts/install-deps.sh:
#   corridor       the synthetic corridor, generated on first use (120 frames, 640x480, colour +
#                  depth, ground truth, scene mesh, door-frame model)
#   corridor-slow  the same corridor walked three times slower (360 frames): a model tracker
#                  without aiding must follow the door frames from frame to frame (1.5 cm per
#                  frame here; at 4.5 cm it loses them at once)
#   castle-simu    ViSP's Castle-simu (Debian visp-images-data): 40 frames, depth, CAO model
#   bench run configs/quickstart.yaml
#     -> a summary on the terminal, results/quickstart/index.html, summary.md, tables.md
#
# Every cell but COLMAP's is sound on every run: measured 2026-12-15 (rev c847639+) on this 2-core machine over
# seeds 1-5 (repeats: 5) at 1 and at 2 threads per run. ATE rmse in mm, mean ± std (min-max):
#                                      2 threads                    1 thread
#   corridor       sfm                 1.29 ± 0.13 (1.10-1.43)      1.63 ± 0.37 (1.07-2.00)
#   corridor       rgbd                1.92 ± 0.16 (1.73-2.11)      the same, to the digit
#     (rgbd with its keyframe bundle adjustment, 2026-12-18, seeds 1-3 at 2 threads: 1.15 ± 0.03)
#   corridor-slow  tracker-model-only  3.81 ± 0.00                  the same
#   corridor-slow  tracker-model+vo    2.55 ± 0.01 (2.53-2.55)      the same
#   castle-simu    sfm                 1.98 ± 0.41 (1.39-2.56)      2.02 ± 0.31 (1.73-2.56)
#   castle-simu    colmap              1.85 ± 0.45 (1.43-2.53)      seed 2 DIVERGED (31 mm, 97 deg)
#   (COLMAP at 2 threads: 7 runs, none diverged, 1.43-12.8 mm; at 1 thread: 7 runs, 2 diverged)
# Registered fraction 1.000 in every run; none of these flagged DIVERGED at the settings below. COLMAP is
# not deterministic at either thread count: seed 1 gave 1.43 and 12.8 mm in two runs at 2 threads
# (both sound) and 1.22 mm and DIVERGED at 1 thread, so its runs are pinned to 2 threads. The matrix takes
# 172 s here (scripts/quickstart.sh, data generation included).
# COLMAP on Castle-simu, measured again later that day (rev 0e01c45, 2 threads, seeds 1-6,
# sequential overlap 8 / 4096 features and exhaustive / 2048): 4 of 12 runs DIVERGED, every
# camera turned by ~90 deg (ATE 33-37 mm). Re-running COLMAP's mapper on the very database of a
# diverged run with init_min_tri_angle 30 instead of 16 made 5 of 5 such runs sound and 1 of 2
# sound runs diverge: the initial pair decides (a planar two-view ambiguity, see #18). Expect the
# COLMAP cell to be flagged DIVERGED in about one quick start in three; it is then marked, never
# shown clean.
# What is not here, and why (measured the same day):
#   - COLMAP on the corridor: it diverged in every try (6 of 6: sequential and exhaustive matching,
#     640 and 320 px, every 3rd and 4th frame, 1 and 2 threads; ATE 0.40-0.91 m on a 5.4 m walk,
#     a stretch of 7 images at 2-3x the scale of the rest). The nightly's 0.9 mm there was luck.
#   - The tracker on the 120-frame corridor without aiding (model-only) loses the door frames at
#     the first step (4.5 cm per frame) and diverges with every feature set and edge setting
#     tried (6 variants); on Castle-simu edges+KLT+depth lose half the frames (edges alone: 7 mm).
#   - RGB-D on Castle-simu: 7.2 mm ATE but half the frames lost and a cloud 14 cm off the model
#     (C2M median above 10 % of the scene: DIVERGED).
name: quickstart
output: results
repeats: 1
timeout: 900          # seconds per run

datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 120, width: 640, height: 480, seed: 1}
  - name: corridor-slow
    type: synthetic
    synthetic: {frames: 360, width: 640, height: 480, seed: 1}
  - name: castle-simu
    type: castle
    # The castle and the cube beside it (chateau.cao alone leaves the cube's points 10-20 cm off).
    reference_mesh: configs/tracker/castle-scene.cao

pipelines:
  - name: sfm
    type: sfm
    only: [corridor, castle-simu]
    params: {pairs: sequential, window: 8, max_keypoints: 2000}
  - name: rgbd
    type: rgbd
    only: [corridor]
  - name: colmap
    type: colmap
    only: [castle-simu]
    threads: 2        # measured: 2 of 7 runs at 1 thread diverge, none of 7 at 2 (above)
    params: {matching: sequential, overlap: 8, max_features: 4096}
  # Edges, KLT points and dense depth (edges alone are pulled onto the walls' texture).
  - name: tracker-model-only
    type: tracker
    only: [corridor-slow]
    params: {mode: model-only, features: edge+klt+depth}
  - name: tracker-model+vo
    type: tracker
    only: [corridor-slow]
    params: {mode: model+vo, features: edge+klt+depth, max_jump: 0.02}

evaluation:
  alignment: sim3
  association: evo
  max_diff: 0.01
  rpe: {delta: 1, unit: frames}
