#!/usr/bin/env bash
# Benchmark: how fast the light commands start (#47). Each command in `bench` (the harness's own
# libraries) and the same command in `bench-full` (every pipeline's libraries: OpenCV, Ceres,
# PCL, ViSP), alternately, RUNS times each (default 20, after one warm-up), in one run; prints the
# median wall time of each, their ratio, the shared libraries each executable loads, and whether
# the targets hold: `bench report --help` under 30 ms, `bench run configs/quickstart.yaml
# --dry-run` under 50 ms.
# Usage: [RUNS=20] scripts/bench-startup.sh
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] && [ -x build/bench-full ] || scripts/build.sh
RUNS=${RUNS:-20} /usr/bin/python3 - <<'PY'
import os, statistics, subprocess, time
runs = int(os.environ["RUNS"])
cases = [("report --help", ["report", "--help"], 0.030),
         ("params sfm", ["params", "sfm"], None),
         ("run configs/quickstart.yaml --dry-run", ["run", "configs/quickstart.yaml", "--dry-run"], 0.050)]
def wall(exe, args):
    t0 = time.perf_counter()
    r = subprocess.run([exe] + args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    t = time.perf_counter() - t0
    if r.returncode != 0:
        raise SystemExit("bench-startup: %s %s failed: %s" % (exe, " ".join(args), r.stderr.decode()[-400:]))
    return t
def libs(exe):
    out = subprocess.run(["ldd", exe], capture_output=True, text=True).stdout
    return sum(1 for line in out.splitlines() if line.strip())
print("shared libraries loaded: bench %d, bench-full %d" % (libs("build/bench"), libs("build/bench-full")))
ok = True
for name, args, target in cases:
    wall("build/bench", args); wall("build/bench-full", args)  # warm-up
    a, b = [], []
    for _ in range(runs):
        a.append(wall("build/bench", args))
        b.append(wall("build/bench-full", args))
    ma, mb = statistics.median(a), statistics.median(b)
    verdict = ""
    if target is not None:
        met = ma < target
        ok = ok and met
        verdict = "  (target < %.0f ms: %s)" % (1000 * target, "met" if met else "NOT met")
    print("%-40s bench %6.1f ms   bench-full %6.1f ms   ratio %.3f%s" % (name, 1000 * ma, 1000 * mb, ma / mb, verdict))
print("median of %d runs each, alternating" % runs)
raise SystemExit(0 if ok else 1)
PY
