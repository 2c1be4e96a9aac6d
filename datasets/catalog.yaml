# The dataset catalogue: one entry per downloadable sequence (`bench data list` shows them).
# Read by `bench data` and by configs that name a dataset with `source: NAME`.
#
# Per entry: name, loader (a dataset type), url (or files: a list of {url, sha256, bytes,
# extract, archive}), sha256 and bytes where pinned, folder (the dataset's root inside the
# extracted tree), licence, citation; optional: extract (archive members to unpack, path
# prefixes; default the folder), nested (unpack zip files found inside), mirror (where the
# extracted dataset sits in a local mirror, BENCH_DATA_MIRROR), note. Groups give defaults.
#
# Checksums: none of these publishers prints a SHA-256, so none is pinned here yet. The first
# download records the file's SHA-256 and size in the cache; `bench data pin NAME` writes them
# into this file, and from then on every fetch and `bench data verify` checks them. Sizes are
# unknown until pinned (`bench data list --remote` asks the servers).
version: 1
groups:
  - group: tum
    loader: tum
    licence: "CC BY 4.0"
    citation: "J. Sturm, N. Engelhard, F. Endres, W. Burgard, D. Cremers: A Benchmark for the Evaluation of RGB-D SLAM Systems. IROS 2012"
    homepage: https://cvg.cit.tum.de/data/datasets/rgbd-dataset
    entries:
      - name: tum/fr1_xyz
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_xyz.tgz
        folder: rgbd_dataset_freiburg1_xyz
        note: "the comparison paper's 'Rgbd freiburg1' is fr1_xyz or fr1_desk (it does not say which)"
      - name: tum/fr1_rpy
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_rpy.tgz
        folder: rgbd_dataset_freiburg1_rpy
        note: "used by the comparison paper (Freiburg1 rpy)"
      - name: tum/fr1_360
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_360.tgz
        folder: rgbd_dataset_freiburg1_360
        note: "used by the comparison paper (Rgbd freiburg1_360)"
      - name: tum/fr1_desk
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_desk.tgz
        folder: rgbd_dataset_freiburg1_desk
        note: "the comparison paper's 'Rgbd freiburg1' is fr1_xyz or fr1_desk (it does not say which)"
      - name: tum/fr1_desk2
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_desk2.tgz
        folder: rgbd_dataset_freiburg1_desk2
      - name: tum/fr1_floor
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_floor.tgz
        folder: rgbd_dataset_freiburg1_floor
      - name: tum/fr1_room
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_room.tgz
        folder: rgbd_dataset_freiburg1_room
      - name: tum/fr1_plant
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_plant.tgz
        folder: rgbd_dataset_freiburg1_plant
      - name: tum/fr1_teddy
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_dataset_freiburg1_teddy.tgz
        folder: rgbd_dataset_freiburg1_teddy
      - name: tum/fr2_xyz
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_xyz.tgz
        folder: rgbd_dataset_freiburg2_xyz
      - name: tum/fr2_rpy
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_rpy.tgz
        folder: rgbd_dataset_freiburg2_rpy
      - name: tum/fr2_desk
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_desk.tgz
        folder: rgbd_dataset_freiburg2_desk
      - name: tum/fr2_360_hemisphere
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_360_hemisphere.tgz
        folder: rgbd_dataset_freiburg2_360_hemisphere
      - name: tum/fr2_360_kidnap
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_360_kidnap.tgz
        folder: rgbd_dataset_freiburg2_360_kidnap
      - name: tum/fr2_large_no_loop
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_large_no_loop.tgz
        folder: rgbd_dataset_freiburg2_large_no_loop
      - name: tum/fr2_large_with_loop
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_large_with_loop.tgz
        folder: rgbd_dataset_freiburg2_large_with_loop
      - name: tum/fr2_pioneer_360
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_pioneer_360.tgz
        folder: rgbd_dataset_freiburg2_pioneer_360
      - name: tum/fr2_pioneer_slam
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg2/rgbd_dataset_freiburg2_pioneer_slam.tgz
        folder: rgbd_dataset_freiburg2_pioneer_slam
      - name: tum/fr3_long_office_household
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_long_office_household.tgz
        folder: rgbd_dataset_freiburg3_long_office_household
      - name: tum/fr3_structure_texture_far
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_structure_texture_far.tgz
        folder: rgbd_dataset_freiburg3_structure_texture_far
      - name: tum/fr3_structure_texture_near
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_structure_texture_near.tgz
        folder: rgbd_dataset_freiburg3_structure_texture_near
      - name: tum/fr3_nostructure_texture_far
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_nostructure_texture_far.tgz
        folder: rgbd_dataset_freiburg3_nostructure_texture_far
      - name: tum/fr3_sitting_xyz
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_sitting_xyz.tgz
        folder: rgbd_dataset_freiburg3_sitting_xyz
      - name: tum/fr3_walking_xyz
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_walking_xyz.tgz
        folder: rgbd_dataset_freiburg3_walking_xyz
      - name: tum/fr3_walking_static
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_walking_static.tgz
        folder: rgbd_dataset_freiburg3_walking_static
      - name: tum/fr3_walking_halfsphere
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_walking_halfsphere.tgz
        folder: rgbd_dataset_freiburg3_walking_halfsphere
      - name: tum/fr3_cabinet
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_cabinet.tgz
        folder: rgbd_dataset_freiburg3_cabinet
      - name: tum/fr3_large_cabinet
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_large_cabinet.tgz
        folder: rgbd_dataset_freiburg3_large_cabinet
      - name: tum/fr3_teddy
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg3/rgbd_dataset_freiburg3_teddy.tgz
        folder: rgbd_dataset_freiburg3_teddy
  - group: eth3d-slam
    loader: tum
    licence: "CC BY-NC-SA 4.0"
    citation: "T. Schops, T. Sattler, M. Pollefeys: BAD SLAM: Bundle Adjusted Direct RGB-D SLAM. CVPR 2019"
    homepage: https://www.eth3d.net/slam_datasets
    entries:
      - name: eth3d/cables_1
        url: https://www.eth3d.net/data/slam/datasets/cables_1_rgbd.zip
        folder: cables_1
      - name: eth3d/cables_2
        url: https://www.eth3d.net/data/slam/datasets/cables_2_rgbd.zip
        folder: cables_2
      - name: eth3d/cables_3
        url: https://www.eth3d.net/data/slam/datasets/cables_3_rgbd.zip
        folder: cables_3
      - name: eth3d/camera_shake_1
        url: https://www.eth3d.net/data/slam/datasets/camera_shake_1_rgbd.zip
        folder: camera_shake_1
      - name: eth3d/camera_shake_2
        url: https://www.eth3d.net/data/slam/datasets/camera_shake_2_rgbd.zip
        folder: camera_shake_2
      - name: eth3d/camera_shake_3
        url: https://www.eth3d.net/data/slam/datasets/camera_shake_3_rgbd.zip
        folder: camera_shake_3
      - name: eth3d/ceiling_1
        url: https://www.eth3d.net/data/slam/datasets/ceiling_1_rgbd.zip
        folder: ceiling_1
      - name: eth3d/ceiling_2
        url: https://www.eth3d.net/data/slam/datasets/ceiling_2_rgbd.zip
        folder: ceiling_2
      - name: eth3d/desk_3
        url: https://www.eth3d.net/data/slam/datasets/desk_3_rgbd.zip
        folder: desk_3
      - name: eth3d/desk_changing_1
        url: https://www.eth3d.net/data/slam/datasets/desk_changing_1_rgbd.zip
        folder: desk_changing_1
      - name: eth3d/einstein_1
        url: https://www.eth3d.net/data/slam/datasets/einstein_1_rgbd.zip
        folder: einstein_1
      - name: eth3d/einstein_2
        url: https://www.eth3d.net/data/slam/datasets/einstein_2_rgbd.zip
        folder: einstein_2
      - name: eth3d/einstein_dark
        url: https://www.eth3d.net/data/slam/datasets/einstein_dark_rgbd.zip
        folder: einstein_dark
      - name: eth3d/einstein_flashlight
        url: https://www.eth3d.net/data/slam/datasets/einstein_flashlight_rgbd.zip
        folder: einstein_flashlight
      - name: eth3d/einstein_global_light_changes_1
        url: https://www.eth3d.net/data/slam/datasets/einstein_global_light_changes_1_rgbd.zip
        folder: einstein_global_light_changes_1
      - name: eth3d/einstein_global_light_changes_2
        url: https://www.eth3d.net/data/slam/datasets/einstein_global_light_changes_2_rgbd.zip
        folder: einstein_global_light_changes_2
      - name: eth3d/einstein_global_light_changes_3
        url: https://www.eth3d.net/data/slam/datasets/einstein_global_light_changes_3_rgbd.zip
        folder: einstein_global_light_changes_3
      - name: eth3d/kidnap_1
        url: https://www.eth3d.net/data/slam/datasets/kidnap_1_rgbd.zip
        folder: kidnap_1
      - name: eth3d/kidnap_dark
        url: https://www.eth3d.net/data/slam/datasets/kidnap_dark_rgbd.zip
        folder: kidnap_dark
      - name: eth3d/large_loop_1
        url: https://www.eth3d.net/data/slam/datasets/large_loop_1_rgbd.zip
        folder: large_loop_1
      - name: eth3d/mannequin_1
        url: https://www.eth3d.net/data/slam/datasets/mannequin_1_rgbd.zip
        folder: mannequin_1
      - name: eth3d/mannequin_3
        url: https://www.eth3d.net/data/slam/datasets/mannequin_3_rgbd.zip
        folder: mannequin_3
      - name: eth3d/mannequin_4
        url: https://www.eth3d.net/data/slam/datasets/mannequin_4_rgbd.zip
        folder: mannequin_4
      - name: eth3d/mannequin_5
        url: https://www.eth3d.net/data/slam/datasets/mannequin_5_rgbd.zip
        folder: mannequin_5
      - name: eth3d/mannequin_7
        url: https://www.eth3d.net/data/slam/datasets/mannequin_7_rgbd.zip
        folder: mannequin_7
      - name: eth3d/mannequin_face_1
        url: https://www.eth3d.net/data/slam/datasets/mannequin_face_1_rgbd.zip
        folder: mannequin_face_1
      - name: eth3d/mannequin_face_2
        url: https://www.eth3d.net/data/slam/datasets/mannequin_face_2_rgbd.zip
        folder: mannequin_face_2
      - name: eth3d/mannequin_face_3
        url: https://www.eth3d.net/data/slam/datasets/mannequin_face_3_rgbd.zip
        folder: mannequin_face_3
      - name: eth3d/mannequin_head
        url: https://www.eth3d.net/data/slam/datasets/mannequin_head_rgbd.zip
        folder: mannequin_head
      - name: eth3d/motion_1
        url: https://www.eth3d.net/data/slam/datasets/motion_1_rgbd.zip
        folder: motion_1
      - name: eth3d/planar_2
        url: https://www.eth3d.net/data/slam/datasets/planar_2_rgbd.zip
        folder: planar_2
      - name: eth3d/planar_3
        url: https://www.eth3d.net/data/slam/datasets/planar_3_rgbd.zip
        folder: planar_3
      - name: eth3d/plant_1
        url: https://www.eth3d.net/data/slam/datasets/plant_1_rgbd.zip
        folder: plant_1
      - name: eth3d/plant_2
        url: https://www.eth3d.net/data/slam/datasets/plant_2_rgbd.zip
        folder: plant_2
      - name: eth3d/plant_3
        url: https://www.eth3d.net/data/slam/datasets/plant_3_rgbd.zip
        folder: plant_3
      - name: eth3d/plant_4
        url: https://www.eth3d.net/data/slam/datasets/plant_4_rgbd.zip
        folder: plant_4
      - name: eth3d/plant_5
        url: https://www.eth3d.net/data/slam/datasets/plant_5_rgbd.zip
        folder: plant_5
      - name: eth3d/plant_dark
        url: https://www.eth3d.net/data/slam/datasets/plant_dark_rgbd.zip
        folder: plant_dark
      - name: eth3d/plant_scene_1
        url: https://www.eth3d.net/data/slam/datasets/plant_scene_1_rgbd.zip
        folder: plant_scene_1
      - name: eth3d/plant_scene_2
        url: https://www.eth3d.net/data/slam/datasets/plant_scene_2_rgbd.zip
        folder: plant_scene_2
      - name: eth3d/plant_scene_3
        url: https://www.eth3d.net/data/slam/datasets/plant_scene_3_rgbd.zip
        folder: plant_scene_3
      - name: eth3d/reflective_1
        url: https://www.eth3d.net/data/slam/datasets/reflective_1_rgbd.zip
        folder: reflective_1
      - name: eth3d/repetitive
        url: https://www.eth3d.net/data/slam/datasets/repetitive_rgbd.zip
        folder: repetitive
      - name: eth3d/sfm_bench
        url: https://www.eth3d.net/data/slam/datasets/sfm_bench_rgbd.zip
        folder: sfm_bench
      - name: eth3d/sfm_garden
        url: https://www.eth3d.net/data/slam/datasets/sfm_garden_rgbd.zip
        folder: sfm_garden
      - name: eth3d/sfm_house_loop
        url: https://www.eth3d.net/data/slam/datasets/sfm_house_loop_rgbd.zip
        folder: sfm_house_loop
      - name: eth3d/sfm_lab_room_1
        url: https://www.eth3d.net/data/slam/datasets/sfm_lab_room_1_rgbd.zip
        folder: sfm_lab_room_1
      - name: eth3d/sfm_lab_room_2
        url: https://www.eth3d.net/data/slam/datasets/sfm_lab_room_2_rgbd.zip
        folder: sfm_lab_room_2
      - name: eth3d/sofa_1
        url: https://www.eth3d.net/data/slam/datasets/sofa_1_rgbd.zip
        folder: sofa_1
      - name: eth3d/sofa_2
        url: https://www.eth3d.net/data/slam/datasets/sofa_2_rgbd.zip
        folder: sofa_2
      - name: eth3d/sofa_3
        url: https://www.eth3d.net/data/slam/datasets/sofa_3_rgbd.zip
        folder: sofa_3
      - name: eth3d/sofa_4
        url: https://www.eth3d.net/data/slam/datasets/sofa_4_rgbd.zip
        folder: sofa_4
      - name: eth3d/sofa_dark_1
        url: https://www.eth3d.net/data/slam/datasets/sofa_dark_1_rgbd.zip
        folder: sofa_dark_1
      - name: eth3d/sofa_dark_2
        url: https://www.eth3d.net/data/slam/datasets/sofa_dark_2_rgbd.zip
        folder: sofa_dark_2
      - name: eth3d/sofa_dark_3
        url: https://www.eth3d.net/data/slam/datasets/sofa_dark_3_rgbd.zip
        folder: sofa_dark_3
      - name: eth3d/sofa_shake
        url: https://www.eth3d.net/data/slam/datasets/sofa_shake_rgbd.zip
        folder: sofa_shake
      - name: eth3d/table_3
        url: https://www.eth3d.net/data/slam/datasets/table_3_rgbd.zip
        folder: table_3
      - name: eth3d/table_4
        url: https://www.eth3d.net/data/slam/datasets/table_4_rgbd.zip
        folder: table_4
      - name: eth3d/table_7
        url: https://www.eth3d.net/data/slam/datasets/table_7_rgbd.zip
        folder: table_7
      - name: eth3d/vicon_light_1
        url: https://www.eth3d.net/data/slam/datasets/vicon_light_1_rgbd.zip
        folder: vicon_light_1
      - name: eth3d/vicon_light_2
        url: https://www.eth3d.net/data/slam/datasets/vicon_light_2_rgbd.zip
        folder: vicon_light_2
  - group: eth3d-highres
    loader: eth3d
    licence: "CC BY-NC-SA 4.0"
    citation: "T. Schops, J. L. Schonberger, S. Galliani, T. Sattler, K. Schindler, M. Pollefeys, A. Geiger: A Multi-View Stereo Benchmark with High-Resolution Images and Multi-Camera Videos. CVPR 2017"
    homepage: https://www.eth3d.net/datasets
    entries:
      - name: eth3d-highres/courtyard
        url: https://www.eth3d.net/data/courtyard_dslr_undistorted.7z
        folder: courtyard
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/delivery_area
        url: https://www.eth3d.net/data/delivery_area_dslr_undistorted.7z
        folder: delivery_area
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/electro
        url: https://www.eth3d.net/data/electro_dslr_undistorted.7z
        folder: electro
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/facade
        url: https://www.eth3d.net/data/facade_dslr_undistorted.7z
        folder: facade
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/relief
        url: https://www.eth3d.net/data/relief_dslr_undistorted.7z
        folder: relief
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/terrace
        url: https://www.eth3d.net/data/terrace_dslr_undistorted.7z
        folder: terrace
        note: "one of the six ETH3D sets of the comparison paper"
      - name: eth3d-highres/kicker
        url: https://www.eth3d.net/data/kicker_dslr_undistorted.7z
        folder: kicker
      - name: eth3d-highres/meadow
        url: https://www.eth3d.net/data/meadow_dslr_undistorted.7z
        folder: meadow
      - name: eth3d-highres/office
        url: https://www.eth3d.net/data/office_dslr_undistorted.7z
        folder: office
      - name: eth3d-highres/pipes
        url: https://www.eth3d.net/data/pipes_dslr_undistorted.7z
        folder: pipes
      - name: eth3d-highres/playground
        url: https://www.eth3d.net/data/playground_dslr_undistorted.7z
        folder: playground
      - name: eth3d-highres/relief_2
        url: https://www.eth3d.net/data/relief_2_dslr_undistorted.7z
        folder: relief_2
      - name: eth3d-highres/terrains
        url: https://www.eth3d.net/data/terrains_dslr_undistorted.7z
        folder: terrains
  - group: 7scenes
    loader: 7scenes
    licence: "Microsoft Research non-commercial licence (see the homepage)"
    citation: "J. Shotton, B. Glocker, C. Zach, S. Izadi, A. Criminisi, A. Fitzgibbon: Scene Coordinate Regression Forests for Camera Relocalization in RGB-D Images. CVPR 2013"
    homepage: https://www.microsoft.com/en-us/research/project/rgb-d-dataset-7-scenes/
    entries:
      - name: 7scenes/chess
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/chess.zip
        folder: chess/seq-01
        extract: [chess/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/fire
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/fire.zip
        folder: fire/seq-01
        extract: [fire/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/heads
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/heads.zip
        folder: heads/seq-01
        extract: [heads/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/office
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/office.zip
        folder: office/seq-01
        extract: [office/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/pumpkin
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/pumpkin.zip
        folder: pumpkin/seq-01
        extract: [pumpkin/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/redkitchen
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/redkitchen.zip
        folder: redkitchen/seq-01
        extract: [redkitchen/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/stairs
        url: http://download.microsoft.com/download/2/8/5/28564B23-0828-408F-8631-23B1EFF1DAC8/stairs.zip
        folder: stairs/seq-01
        extract: [stairs/seq-01.zip]
        nested: true
        note: "sequence seq-01 (the archive holds every sequence as an inner zip)"
      - name: 7scenes/redkitchen-demo
        url: https://github.com/andyzeng/tsdf-fusion-python/archive/refs/heads/master.zip
        folder: tsdf-fusion-python-master/data
        mirror: 7scenes-redkitchen
        note: "the first 1000 frames of redkitchen as published with tsdf-fusion-python (colour as JPEG, camera-intrinsics.txt); the ../shared mirror holds frames 0-599; a branch archive: pin it after the first download"
  - group: strecha
    loader: strecha
    licence: "research use (see the homepage)"
    citation: "C. Strecha, W. von Hansen, L. Van Gool, P. Fua, U. Thoennessen: On Benchmarking Camera Calibration and Multi-View Stereo for High Resolution Imagery. CVPR 2008"
    homepage: https://github.com/openMVG/SfM_quality_evaluation
    entries:
      - name: strecha/fountain-P11
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/fountain-P11
        mirror: strecha/fountain-P11
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
      - name: strecha/Herz-Jesus-P8
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/Herz-Jesus-P8
        mirror: strecha/Herz-Jesus-P8
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
      - name: strecha/entry-P10
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/entry-P10
        mirror: strecha/entry-P10
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
      - name: strecha/castle-P19
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/castle-P19
        mirror: strecha/castle-P19
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
      - name: strecha/castle-P30
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/castle-P30
        mirror: strecha/castle-P30
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
      - name: strecha/Herz-Jesus-P25
        url: https://github.com/openMVG/SfM_quality_evaluation/archive/refs/heads/master.zip
        folder: SfM_quality_evaluation-master/Benchmarking_Camera_Calibration_2008/Herz-Jesus-P25
        mirror: strecha/Herz-Jesus-P25
        note: "from openMVG's copy (one archive for the six sets, downloaded once); a branch archive: pin it after the first download"
  - group: euroc
    loader: euroc
    licence: "non-commercial research use (see the homepage)"
    citation: "M. Burri, J. Nikolic, P. Gohl, T. Schneider, J. Rehder, S. Omari, M. W. Achtelik, R. Siegwart: The EuRoC micro aerial vehicle datasets. IJRR 2016"
    homepage: https://projects.asl.ethz.ch/datasets/doku.php?id=kmavvisualinertialdatasets
    entries:
      - name: euroc/MH_01_easy
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/machine_hall/MH_01_easy/MH_01_easy.zip
        folder: mav0
      - name: euroc/MH_02_easy
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/machine_hall/MH_02_easy/MH_02_easy.zip
        folder: mav0
      - name: euroc/MH_03_medium
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/machine_hall/MH_03_medium/MH_03_medium.zip
        folder: mav0
      - name: euroc/MH_04_difficult
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/machine_hall/MH_04_difficult/MH_04_difficult.zip
        folder: mav0
      - name: euroc/MH_05_difficult
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/machine_hall/MH_05_difficult/MH_05_difficult.zip
        folder: mav0
      - name: euroc/V1_01_easy
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room1/V1_01_easy/V1_01_easy.zip
        folder: mav0
      - name: euroc/V1_02_medium
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room1/V1_02_medium/V1_02_medium.zip
        folder: mav0
      - name: euroc/V1_03_difficult
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room1/V1_03_difficult/V1_03_difficult.zip
        folder: mav0
      - name: euroc/V2_01_easy
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room2/V2_01_easy/V2_01_easy.zip
        folder: mav0
      - name: euroc/V2_02_medium
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room2/V2_02_medium/V2_02_medium.zip
        folder: mav0
      - name: euroc/V2_03_difficult
        url: http://robotics.ethz.ch/~asl-datasets/ijrr_euroc_mav_dataset/vicon_room2/V2_03_difficult/V2_03_difficult.zip
        folder: mav0
  - group: kitti
    loader: kitti
    licence: "CC BY-NC-SA 3.0"
    citation: "A. Geiger, P. Lenz, R. Urtasun: Are we ready for Autonomous Driving? The KITTI Vision Benchmark Suite. CVPR 2012"
    homepage: https://www.cvlibs.net/datasets/kitti/eval_odometry.php
    entries:
      - name: kitti/00
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/00/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/00/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/00.txt]
        folder: dataset/sequences/00
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/01
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/01/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/01/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/01.txt]
        folder: dataset/sequences/01
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/02
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/02/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/02/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/02.txt]
        folder: dataset/sequences/02
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/03
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/03/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/03/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/03.txt]
        folder: dataset/sequences/03
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/04
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/04/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/04/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/04.txt]
        folder: dataset/sequences/04
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/05
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/05/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/05/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/05.txt]
        folder: dataset/sequences/05
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/06
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/06/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/06/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/06.txt]
        folder: dataset/sequences/06
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/07
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/07/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/07/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/07.txt]
        folder: dataset/sequences/07
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/08
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/08/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/08/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/08.txt]
        folder: dataset/sequences/08
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/09
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/09/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/09/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/09.txt]
        folder: dataset/sequences/09
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
      - name: kitti/10
        files:
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_gray.zip
            extract: [dataset/sequences/10/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_calib.zip
            extract: [dataset/sequences/10/]
          - url: https://s3.eu-central-1.amazonaws.com/avg-kitti/data_odometry_poses.zip
            extract: [dataset/poses/10.txt]
        folder: dataset/sequences/10
        note: "left grey camera (image_0) with the ground-truth poses; the three archives hold all 22 sequences and are downloaded once"
  - group: icl-nuim
    loader: icl-nuim
    licence: "CC BY 3.0"
    citation: "A. Handa, T. Whelan, J. McDonald, A. J. Davison: A Benchmark for RGB-D Visual Odometry, 3D Reconstruction and SLAM. ICRA 2014"
    homepage: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/iclnuim.html
    entries:
      - name: icl-nuim/lr_kt0
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/living_room_traj0_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/livingRoom0.gt.freiburg
            archive: false
        folder: ""
        note: "living room, trajectory 0 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/lr_kt1
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/living_room_traj1_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/livingRoom1.gt.freiburg
            archive: false
        folder: ""
        note: "living room, trajectory 1 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/lr_kt2
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/living_room_traj2_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/livingRoom2.gt.freiburg
            archive: false
        folder: ""
        note: "living room, trajectory 2 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/lr_kt3
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/living_room_traj3_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/livingRoom3.gt.freiburg
            archive: false
        folder: ""
        note: "living room, trajectory 3 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/of_kt0
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/traj0_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/traj0.gt.freiburg
            archive: false
        folder: ""
        note: "office room, trajectory 0 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/of_kt1
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/traj1_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/traj1.gt.freiburg
            archive: false
        folder: ""
        note: "office room, trajectory 1 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/of_kt2
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/traj2_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/traj2.gt.freiburg
            archive: false
        folder: ""
        note: "office room, trajectory 2 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
      - name: icl-nuim/of_kt3
        files:
          - url: https://www.doc.ic.ac.uk/~ahanda/traj3_frei_png.tar.gz
          - url: https://www.doc.ic.ac.uk/~ahanda/VaFRIC/traj3.gt.freiburg
            archive: false
        folder: ""
        note: "office room, trajectory 3 (TUM-compatible PNGs); the camera convention (fy sign) is measured on load"
