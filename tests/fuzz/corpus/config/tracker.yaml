# The model-aided tracker (issue #6): ViSP model-based tracking on a 3D model, aided by the RGB-D
# odometry, in its three modes side by side, on the synthetic corridor (door-frame model
# doors.cao, generated on first use) and on ViSP's Castle-simu (Debian visp-images-data); ViSP's
# real mbt/cube sequence runs model-only (no depth), initialised from cube.0.pos, and by PnP from
# cube.init and the pixel positions in its first image (configs/tracker/cube.0.px).
# Poses are in the model's frame, so they are evaluated without alignment.
#   bench run configs/tracker.yaml      ->  results/tracker/summary.md
name: tracker
output: results
timeout: 900

datasets:
  - name: corridor
    type: synthetic
    synthetic: {frames: 120, width: 640, height: 480, seed: 1}
  - name: castle-simu
    type: castle
    # The castle and the cube beside it (chateau.cao alone leaves the cube's points 10-20 cm off).
    reference_mesh: configs/tracker/castle-scene.cao
  - name: cube
    type: visp-mbt
    path: ${VISP_IMAGES:-/usr/share/visp-images-data/ViSP-images}/mbt/cube

pipelines:
  # ViSP's classic moving-edge tracker, the same settings on both sets.
  - name: model-only
    type: tracker
    only: [corridor, castle-simu]
    params: {mode: model-only}
  - name: vo-only
    type: tracker
    only: [corridor, castle-simu]
    params: {mode: vo-only}
  - name: model+vo
    type: tracker
    only: [corridor, castle-simu]
    params: {mode: model+vo}
  # Edges, KLT points and dense depth: on the corridor's textured walls edges alone are pulled
  # onto texture; the depth of the door frames and KLT points hold the pose.
  - name: model-only-kd
    type: tracker
    only: [corridor]
    params: {mode: model-only, features: edge+klt+depth}
  - name: model+vo-kd
    type: tracker
    only: [corridor]
    params: {mode: model+vo, features: edge+klt+depth, max_jump: 0.02}
  - name: model-only-cube
    type: tracker
    only: [cube]
    params: {mode: model-only, features: edge+klt, init: pose_file, init_pose_file: cube.0.pos, xml: cube.xml}
  - name: model-only-cube-pnp
    type: tracker
    only: [cube]
    params: {mode: model-only, features: edge+klt, init: points, init_points: cube.init, init_pixels: configs/tracker/cube.0.px, xml: cube.xml}

evaluation:
  alignment: none
  association: evo
  max_diff: 0.01
