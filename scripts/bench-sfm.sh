#!/usr/bin/env bash
# Benchmark: the SURF SfM baseline beside COLMAP on the three Strecha sets at full resolution, in
# one run (configs/strecha.yaml). Prints ATE rmse (Sim(3)), registered images and wall time of
# both, and the time ratio. Target: every image registered, ATE no worse than COLMAP's, time at
# most a quarter of COLMAP's. Needs ../shared (or BENCH_SHARED_DIR).
# Both pipelines are randomised (RANSAC): REPEATS=N (default 1) runs every cell N times with
# seeds 1..N and prints mean ± std; differences below the spread are not differences.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
out=${BENCH_RESULTS:-results}
repeats=${REPEATS:-1}
cfg=$(mktemp --suffix=.yaml)
trap 'rm -f "$cfg"' EXIT
sed "s/^timeout: .*/&\nrepeats: $repeats/" configs/strecha.yaml > "$cfg"
build/bench run "$cfg" || true   # failed cells still give a table
/usr/bin/python3 - "$out/strecha/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rows = {(r["dataset"], r["pipeline"]): r for r in s["rows"]}
def get(r, k, what="mean"):
    return r["metrics"][k][what] if r and r["ok"] and k in r["metrics"] else float("nan")
def ate(r):
    return f'{1000*get(r, "ate_rmse"):.2f} ± {1000*get(r, "ate_rmse", "std"):.2f}'
print(f'mean ± std over {s["rows"][0]["runs"] if s["rows"] else 0} runs per cell')
print(f'{"dataset":16} {"sfm ATE mm":>14} {"colmap ATE mm":>14} {"sfm reg":>8} {"colmap reg":>10} {"sfm s":>8} {"colmap s":>9} {"time ratio":>10}')
for d in s["datasets"]:
    a, b = rows.get((d, "sfm")), rows.get((d, "colmap"))
    ta, tb = get(a, "wall_time"), get(b, "wall_time")
    print(f'{d:16} {ate(a):>14} {ate(b):>14} {get(a,"registered"):8.2f} {get(b,"registered"):10.2f} '
          f'{ta:8.1f} {tb:9.1f} {ta/tb if tb == tb and tb > 0 else float("nan"):10.3f}')
PY
