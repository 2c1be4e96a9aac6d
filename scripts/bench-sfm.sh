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
  /usr/bin/python3 - "$out/$set/summary.json" "$out/$set/runs" <<'PY'
import json, os, subprocess, sys, tempfile
s = json.load(open(sys.argv[1]))
runs_dir = sys.argv[2]
rows = {(r["dataset"], r["pipeline"]): r for r in s["rows"]}
def get(r, k, what="mean"):
    return r["metrics"][k][what] if r and r["ok"] and k in r["metrics"] else None
def ate(r):
    m, sd = get(r, "ate_rmse"), get(r, "ate_rmse", "std")
    return "FAILED" if m is None else f"{1000 * m:.2f} ± {1000 * (sd or 0):.2f}"
def views(r):
    # the views each repeat registered, F for a failed repeat
    failed = {f["repeat"] for f in r["failures"]}
    got = iter(r["frames"].get("registered", [])) if "frames" in r else iter(())
    return ",".join("F" if k in failed else str(next(got, "not in the summary")) for k in range(r["runs"])) + f' of {expected.get(r["dataset"], "an unknown number (no repeat ran)")}'
expected = {r["dataset"]: r["frames"]["expected"] for r in s["rows"] if "frames" in r}  # a cell whose every repeat failed has none
runs = s["rows"][0]["runs"] if s["rows"] else 0
print(f"mean ± std over the successful of {runs} runs per cell (ok: how many); time ratio: the pipeline's wall time over colmap's")
print(f'{"dataset":14} {"pipeline":16} {"ATE mm":>14} {"ok":>5} {"views registered":>20} {"wall s":>7} {"time ratio":>11}')
notes = []
for d in s["datasets"]:
    ref = rows.get((d, "colmap"))
    tb = get(ref, "wall_time")
    for p in s["pipelines"]:
        a = rows.get((d, p))
        if a is None:
            continue
        ta = get(a, "wall_time")
        ratio = "colmap FAILED" if tb is None else ("FAILED" if ta is None else f"{ta / tb:.3f}")
        wall = "FAILED" if ta is None else f"{ta:.1f}"
        flag = " PARTIAL" if a["partial"] else ""
        print(f'{d:14} {p:16} {ate(a):>14} {a["ok"]:>2}/{a["runs"]:<2} {views(a):>20} {wall:>7} {ratio:>11}{flag}')
        for f in a["failures"][:1]:
            notes.append(f'{d} / {p}, repeat {f["repeat"]} (of {len(a["failures"])} failed): {f["error"][:160]}')
        for q in a["partial"][:1]:
            notes.append(f'{d} / {p}, PARTIAL repeat {q["repeat"]}: {q["reason"][:160]}')
if notes:
    print("why:")
    print("\n".join("  " + n for n in notes))

# ATE on the views both registered: each repeat's trajectory and COLMAP's of the same seed, cut
# to their common frames (at least 3), evaluated by `bench eval` as the run was (sim3). A pipeline
# that registers more is not judged on views COLMAP never had.
def poses(path):
    with open(path) as f:
        return {round(float(l.split()[0]), 4): l for l in f if l.strip() and not l.startswith("#")}
def ate_of(gt, est, stamps, tmp):
    files = []
    for name, src in (("gt", gt), ("est", est)):
        path = os.path.join(tmp, name + ".txt")
        with open(path, "w") as f:
            f.writelines(src[t] for t in stamps)
        files.append(path)
    r = subprocess.run(["build/bench", "eval", "--gt", files[0], "--est", files[1], "--align", "sim3", "--json"], capture_output=True, text=True)
    if r.returncode != 0:  # FAILED with bench eval's reason, never a number
        return "FAILED (" + (r.stderr.strip().splitlines() or ["bench eval exited " + str(r.returncode)])[-1][:120] + ")"
    return f'{1000 * json.loads(r.stdout)["ape"]["translation_m"]["rmse"]:.2f}'
lines = []
with tempfile.TemporaryDirectory() as tmp:
    for d in s["datasets"]:
        for p in s["pipelines"]:
            if p == "colmap":
                continue
            cells = []
            for k in range(runs):
                a, b = (os.path.join(runs_dir, d, q, f"rep-{k}") for q in (p, "colmap"))
                if not all(os.path.exists(os.path.join(x, "trajectory.txt")) for x in (a, b)):
                    continue
                gt, ea, eb = (poses(os.path.join(a, "groundtruth.txt")), poses(os.path.join(a, "trajectory.txt")), poses(os.path.join(b, "trajectory.txt")))
                common = sorted(t for t in ea if t in eb and t in gt)  # stamps to 0.1 ms (each file writes its own digits)
                if len(common) < 3:
                    cells.append(f"seed {k + 1}: FAILED ({len(common)} common views: at least 3 are needed to align)")
                    continue
                few = " (fewer than 7: sim3 fits them)" if len(common) < 7 else ""
                cells.append(f"seed {k + 1}: {ate_of(gt, ea, common, tmp)} vs {ate_of(gt, eb, common, tmp)} mm on {len(common)}{few}")
            if cells:
                lines.append(f"{d:16} {p:20} " + "; ".join(cells))
if lines:
    print("ATE on the views both registered (the pipeline vs colmap, same seed):")
    print("\n".join(lines))
PY
done
