#!/usr/bin/env bash
# Benchmark: the RGB-D variant on the 600 7-Scenes frames (and the synthetic corridor) with
# K = 0 and 10 previous keyframes and with extra random comparisons, beside COLMAP (every 4th
# frame; its full 600-frame figure is in ../shared/datasets/README.md). Prints ATE rmse after
# Sim(3) and SE(3) alignment, frames per second end to end and the per-stage split.
# SKIP_COLMAP=1 leaves COLMAP out. Needs ../shared (or BENCH_SHARED_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
cfg=configs/rgbd.yaml
if [ "${SKIP_COLMAP:-0}" = 1 ]; then
  cfg=$(mktemp --suffix=.yaml)
  sed '/- name: colmap/,$d' configs/rgbd.yaml > "$cfg"
  printf 'evaluation:\n  alignment: sim3\n' >> "$cfg"
fi
build/bench run "$cfg" || true
/usr/bin/python3 - results/rgbd <<'PY'
import json, os, subprocess, sys
run = sys.argv[1]
s = json.load(open(f"{run}/summary.json"))
print(f'{"dataset":20} {"pipeline":16} {"frames":>6} {"ATE sim3 cm":>11} {"ATE se3 cm":>10} {"fps":>6}  stages (ms/frame)')
for r in s["rows"]:
    d, p = r["dataset"], r["pipeline"]
    rep = f"{run}/runs/{d}/{p}/rep-0"
    m = json.load(open(f"{rep}/metrics.json"))
    if m["status"] != "ok":
        print(f"{d:20} {p:16} FAILED: {m.get('error', '')[:60]}"); continue
    n = m["frames"]["total"]
    out = subprocess.run(["build/bench", "eval", "--run", rep, "--align", "se3"], capture_output=True, text=True)
    se3 = json.loads(out.stdout)["ape"]["translation_m"]["rmse"] if out.returncode == 0 else float("nan")
    stages = m["timing"].get("stages_s", {})
    split = " ".join(f"{k} {1000*v/n:.1f}" for k, v in stages.items())
    fps = n / m["timing"]["wall_s"]
    print(f'{d:20} {p:16} {n:6d} {100*m["eval"]["ape"]["translation_m"]["rmse"]:11.2f} {100*se3:10.2f} {fps:6.1f}  {split}')
PY
