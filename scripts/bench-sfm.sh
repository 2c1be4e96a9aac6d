#!/usr/bin/env bash
# Benchmark: the SURF SfM baseline beside COLMAP on the three Strecha sets at full resolution, in
# one run (configs/strecha.yaml). Prints ATE rmse (Sim(3)), registered images and wall time of
# both, and the time ratio. Target: every image registered, ATE no worse than COLMAP's, time at
# most a quarter of COLMAP's. Needs ../shared (or BENCH_SHARED_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
out=${BENCH_RESULTS:-results}
build/bench run configs/strecha.yaml || true   # failed cells still give a table
/usr/bin/python3 - "$out/strecha/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
rows = {(r["dataset"], r["pipeline"]): r for r in s["rows"]}
def get(r, k):
    return r["metrics"][k]["mean"] if r and r["ok"] and k in r["metrics"] else float("nan")
print(f'{"dataset":16} {"sfm ATE mm":>11} {"colmap ATE mm":>14} {"sfm reg":>8} {"colmap reg":>10} {"sfm s":>8} {"colmap s":>9} {"time ratio":>10}')
for d in s["datasets"]:
    a, b = rows.get((d, "sfm")), rows.get((d, "colmap"))
    ta, tb = get(a, "wall_time"), get(b, "wall_time")
    print(f'{d:16} {1000*get(a,"ate_rmse"):11.2f} {1000*get(b,"ate_rmse"):14.2f} {get(a,"registered"):8.2f} {get(b,"registered"):10.2f} '
          f'{ta:8.1f} {tb:9.1f} {ta/tb if tb == tb and tb > 0 else float("nan"):10.3f}')
PY
