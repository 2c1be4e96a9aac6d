# Experiments in miniature (docs/experiments.md), nothing to download: a parameter sweep of the
# in-house SfM baseline (6 combinations) beside its RGB-D variant, on the synthetic corridor and on
# perturbed copies of it (image noise, blur, dropped frames; 3-4 levels each, one axis at a time).
#   bench run configs/experiments.yaml --dry-run     # 8 datasets x 7 pipelines = 56 cells
#   bench run configs/experiments.yaml
#   bench report results/experiments --figures results/experiments/figures
#     -> "Sweep: sfm" and "Robustness: corridor" in the report and in index.html; sweep_sfm_*.pdf and
#        robustness_corridor_*.pdf (ATE and registered fraction against each level, break levels ringed)
name: experiments
output: results
repeats: 1
seed: 1                 # also the perturbations' seed: every pipeline sees the same noisy images
timeout: 900
executor: {jobs: 2}
datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 60, width: 320, height: 240}
    perturb:
      image_noise: [0, 4, 10, 20]   # grey levels (sigma)
      blur: [0, 1, 2.5]             # pixels (sigma)
      drop_frames: [0, 0.3, 0.6]    # share of the frames left out
    perturb_mode: each
pipelines:
  - name: sfm
    type: sfm
    sweep: {max_keypoints: [500, 1500], ratio: [0.6, 0.7, 0.8]}
  - name: rgbd
    type: rgbd
