#!/usr/bin/env bash
# Benchmark: the SURF SfM baseline beside COLMAP, in one run per set of scenes. Prints ATE rmse
# (Sim(3)), registered images and wall time of both, and the time ratio. Target (#18): every image
# registered, ATE no worse than COLMAP's, time at most a quarter of COLMAP's.
#   courtyard  the loop-heavy synthetic courtyard (configs/courtyard.yaml): 30 views of 1920x1280
#              on one loop, generated on first use; nothing to download
#   strecha    the three Strecha sets at full resolution (configs/strecha.yaml); needs ../shared
#              (or BENCH_SHARED_DIR), skipped with a message without it
#   courtyard-2x2  the courtyard with the front end and the mapper swapped between the baseline
#              and COLMAP (configs/courtyard-2x2.yaml): which half an accuracy gap is in
#   rings      the wide-baseline turntable rings (configs/rings.yaml: 14-16 views of 640x480,
#              textured and weakly textured, two objects); target (#42): registered share >=
#              COLMAP's on every ring, ATE <= COLMAP's, time <= 0.25x COLMAP's
# SETS="courtyard strecha rings" (default) picks them. Both pipelines are randomised (RANSAC): REPEATS=N
# (default 1) runs every cell N times with seeds 1..N and prints mean ± std; differences below
# the spread are not differences.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
out=${BENCH_RESULTS:-results}
repeats=${REPEATS:-1}
cfg=$(mktemp --suffix=.yaml)
trap 'rm -f "$cfg"' EXIT
for set in ${SETS:-courtyard strecha rings}; do
  if [ "$set" = strecha ] && [ ! -d "${BENCH_SHARED_DIR:-../shared}/datasets/strecha" ]; then
    echo "== strecha: skipped (no ${BENCH_SHARED_DIR:-../shared}/datasets/strecha; set BENCH_SHARED_DIR)"
    continue
  fi
  [ -f "configs/$set.yaml" ] || { echo "unknown set '$set' (courtyard, strecha, courtyard-2x2, rings)"; exit 2; }
  sed -e "s/^timeout: .*/&\nrepeats: $repeats/" -e "s|^output: .*|output: $out|" "configs/$set.yaml" > "$cfg"
  build/bench run "$cfg" > "$out/bench-sfm-$set.log" 2>&1 || true   # failed cells still give a table
  echo "== $set (configs/$set.yaml; the run's log: $out/bench-sfm-$set.log)"
  /usr/bin/python3 - "$out/$set/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rows = {(r["dataset"], r["pipeline"]): r for r in s["rows"]}
def get(r, k, what="mean"):
    return r["metrics"][k][what] if r and r["ok"] and k in r["metrics"] else float("nan")
def ate(r):
    return f'{1000*get(r, "ate_rmse"):.2f} ± {1000*get(r, "ate_rmse", "std"):.2f}'
runs = s["rows"][0]["runs"] if s["rows"] else 0
print(f"mean ± std over {runs} runs per cell; time ratio: the pipeline's wall time over colmap's")
print(f'{"dataset":16} {"pipeline":20} {"ATE mm":>14} {"registered":>10} {"wall s":>8} {"time ratio":>10}  (registered: the share of the views)')
for d in s["datasets"]:
    ref = rows.get((d, "colmap"))
    tb = get(ref, "wall_time")
    for p in s["pipelines"]:
        a = rows.get((d, p))
        if a is None:
            continue
        ta = get(a, "wall_time")
        ratio = ta / tb if tb == tb and tb > 0 else float("nan")
        print(f'{d:16} {p:20} {ate(a):>14} {get(a,"registered"):10.3f} {ta:8.1f} {ratio:10.3f}')
PY
done
