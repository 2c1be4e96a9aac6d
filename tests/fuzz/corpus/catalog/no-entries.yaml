version: 1
groups:
  - group: g
