name: sources
output: results
datasets:
  - name: fr1
    source: tum/fr1_xyz
    frames: [°, 99]
  - name: k00
    source: kitti/00
    type: kitti
  - name: mh
    source: euroc/MH[_01_easy
pipelines:
  - name::
  - name: corridor
    type: synthetic
    synt"}
