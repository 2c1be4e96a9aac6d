name: e
datasets:
  - {name: d, type: tum, path: /tmp}
pipelines:
  - {name: p, type: external, params: {command: 'true'}}
evaluation:
  alignment: sim3
  align_rotation: positions
  rotation_offset: estimate
  alignment_robust: huber
  robust_threshold: 0.05
  time_offset: -0.125
  offset_range: 0.3
  relative_lengths: [0.5, 1, 2.5]
  pose_auc: true
  pose_auc_thresholds_m: [0.01, 0.1]
  pose_auc_thresholds_deg: [2, 20]
  completeness: true
  coverage_thresholds_m: [0.02]
  rpe: {delta: 0.5, unit: m, all_pairs: true, rel_tol: 0.2}
