name: experiments
seed: 3
datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 10, width: 64, height: 48}
    perturb:
      image_noise: [0, 4, 10]
      blur: [0, 1.5]
      brightness: [0.5, 1, 2]
      depth_noise: [0.01]
      drop_frames: [0, 0.3]
      resolution: [1.0, 0.5]
    perturb_mode: grid
pipelines:
  - name: sfm
    type: sfm
    only: [corridor]
    sweep: {max_keypoints: [500, 1500], ratio: [0.6, 0.7]}
    zip: {min_inliers: [20, 40]}
