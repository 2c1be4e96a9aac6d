#!/usr/bin/env bash
# Benchmark of the executors, measured in one run:
#  1. local: a matrix of independent single-threaded runs (the RGB-D variant, declared threads: 1,
#     on the synthetic corridor, 6 repeats) with --jobs 1 and --jobs 2; prints the wall-time ratio
#     (target on this 2-core machine: at most 0.6).
#  2. slurm (when slurmctld, slurmd and munge are installed and we are root): the same matrix
#     through a single-node cluster started here; prints the SLURM overhead per run (submission to
#     the task's start, as the tasks recorded it) and the wall time beside the local executor's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
bench=$PWD/build/bench
work=$(mktemp -d /tmp/bench-executor.XXXXXX)
cluster_started=0
cleanup() {
  if [ $cluster_started = 1 ]; then scripts/slurm-local-cluster.sh stop "$work/cluster" || true; fi
  rm -rf "$work"
}
trap cleanup EXIT
cat > "$work/matrix.yaml" <<YAML
name: executor-bench
output: $work/results
repeats: 6
datasets:
  - {name: corridor, type: synthetic, path: $work/data, synthetic: {frames: 80, width: 640, height: 480, seed: 1}}
pipelines:
  - {name: rgbd, type: rgbd, threads: 1}
executor:
  slurm: {poll_seconds: 0.5, time: "00:20:00"}
YAML
"$bench" synth "$work/data" --frames 80 --width 640 --height 480 --seed 1 > /dev/null 2>&1 || true
seconds() { python3 -c "import time; print(time.monotonic())"; }
timed() {  # timed OUTPUT_NAME ARGS...
  local out=$1; shift
  sed "s#output: .*#output: $work/$out#" "$work/matrix.yaml" > "$work/$out.yaml"
  local t0 t1
  t0=$(seconds)
  "$bench" run "$work/$out.yaml" --quiet "$@" > /dev/null 2>&1 || { echo "the $out matrix failed" >&2; exit 1; }
  t1=$(seconds)
  python3 -c "print(f'{$t1 - $t0:.2f}')"
}
j1=$(timed jobs1 --jobs 1)
j2=$(timed jobs2 --jobs 2)
python3 - "$j1" "$j2" <<'PY'
import sys
j1, j2 = map(float, sys.argv[1:])
print(f"local executor, 6 single-threaded runs: --jobs 1 {j1:.1f} s, --jobs 2 {j2:.1f} s, ratio {j2 / j1:.2f} (target <= 0.6)")
PY
export PATH=$PATH:/usr/sbin
if command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null && [ "$(id -u)" = 0 ]; then
  eval "$(scripts/slurm-local-cluster.sh start "$work/cluster" 2>/dev/null)"
  cluster_started=1
  js=$(timed slurm --executor slurm)
  python3 - "$work/slurm/executor-bench/slurm/submission-1/report.json" "$js" "$j2" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
o = r["overhead"]
waits = sorted(t["submit_to_start_s"] for t in r["tasks"] if "submit_to_start_s" in t)
print(f"slurm executor (single-node cluster, 2 CPUs): wall {float(sys.argv[2]):.1f} s vs local --jobs 2 {float(sys.argv[3]):.1f} s")
print(f"  submission to start: first task {waits[0]:.2f} s, mean {o['submit_to_start_mean_s']:.2f} s, max {o['submit_to_start_max_s']:.2f} s "
      f"(includes queueing behind the other tasks on 2 CPUs)")
PY
else
  echo "slurm executor: skipped (needs root and slurmctld, slurmd, munge: scripts/install-deps.sh)"
fi
