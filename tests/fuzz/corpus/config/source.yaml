name: sources
output: results
datasets:
  - name: fr1
    source: tum/fr1_xyz
    frames: [0, 99]
  - name: k00
    source: kitti/00
    type: kitti
  - name: mh
    source: euroc/MH_01_easy
pipelines:
  - name: x
    type: external
    params: {command: "true"}
