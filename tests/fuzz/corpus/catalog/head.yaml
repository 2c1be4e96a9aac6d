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
        url: https://cvg.cit.tum.de/rgbd/dataset/freiburg1/rgbd_datase