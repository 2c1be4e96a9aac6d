#!/usr/bin/env bash
# End-to-end test of the SLURM executor on a real single-node cluster started here
# (scripts/slurm-local-cluster.sh): a small matrix through SLURM and through the local executor
# must give the same tables; a task killed by its time limit is a failed run with SLURM's reason;
# --resume resubmits only that run; a rejected submission leaves nothing behind. Every daemon
# started is stopped on exit. Exit 77 (skipped) without SLURM's packages or root.
#   tests/slurm/test_slurm_cluster.sh BENCH_EXE
set -euo pipefail
bench=${1:?usage: $0 BENCH_EXE}
root=$(cd "$(dirname "$0")/../.." && pwd)
PATH=$PATH:/usr/sbin
for tool in slurmctld slurmd munged sbatch; do
  if ! command -v $tool >/dev/null; then
    echo "SKIP: '$tool' not installed (scripts/install-deps.sh installs slurmctld slurmd slurm-client munge)"
    exit 77
  fi
done
if [ "$(id -u)" -ne 0 ]; then echo "SKIP: the single-node cluster needs root"; exit 77; fi

work=$(mktemp -d /tmp/bench-slurm-test.XXXXXX)
cleanup() {
  "$root/scripts/slurm-local-cluster.sh" stop "$work/cluster" || true
  if [ "${KEEP:-0}" = 1 ]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

t0=$(date +%s.%N)
eval "$("$root/scripts/slurm-local-cluster.sh" start "$work/cluster")"
echo "cluster up in $(python3 -c "print(round($(date +%s.%N) - $t0, 1))") s"

# A run SLURM must kill: its own timeout (600 s) is longer than the task's time limit (1 min).
gt=$work/data/tiny/groundtruth.txt
cat > "$work/limit.yaml" <<YAML
name: limit
output: $work/results
datasets:
  - {name: tiny, type: synthetic, path: $work/data/tiny, synthetic: {frames: 24, width: 480, height: 360, seed: 3}}
pipelines:
  - {name: quick, type: external, threads: 1, params: {command: 'cp $gt \$BENCH_TRAJECTORY'}}
  - {name: sleeper, type: external, threads: 1, timeout: 600, params: {command: 'sleep 300'}}
executor:
  slurm: {time: "1", poll_seconds: 1}
YAML
"$bench" run "$work/limit.yaml" --executor slurm > "$work/limit.log" 2>&1 &
limit_pid=$!

# The matrix both executors run: deterministic single-threaded pipelines on the same data.
matrix() {  # matrix OUTPUT
  cat <<YAML
name: m
output: $1
datasets:
  - {name: tiny, type: synthetic, path: $work/data/tiny2, synthetic: {frames: 24, width: 480, height: 360, seed: 3}}
pipelines:
  - {name: rgbd, type: rgbd, threads: 1}
  - {name: sfm, type: sfm, threads: 1, params: {pairs: sequential, window: 5, max_keypoints: 800}}
  - {name: perfect, type: external, threads: 1, params: {command: 'cp $work/data/tiny2/groundtruth.txt \$BENCH_TRAJECTORY'}}
repeats: 2
executor:
  slurm: {poll_seconds: 1, time: "00:10:00"}
YAML
}
matrix "$work/slurm-results" > "$work/m-slurm.yaml"
matrix "$work/local-results" > "$work/m-local.yaml"
"$bench" run "$work/m-slurm.yaml" --executor slurm --quiet || fail "the SLURM matrix failed"
"$bench" run "$work/m-local.yaml" --jobs 2 --quiet || fail "the local matrix failed"
python3 - "$work/slurm-results/m/summary.csv" "$work/local-results/m/summary.csv" <<'PY' || fail "SLURM and local tables differ"
import csv, sys
def rows(p):
    with open(p) as f:
        r = list(csv.DictReader(f))
    # Times and memory differ between executors; every accuracy figure must be the same.
    return [{k: v for k, v in row.items() if not k.startswith(("wall_time", "peak_rss"))} for row in r]
a, b = rows(sys.argv[1]), rows(sys.argv[2])
assert len(a) == 3 and all(r["ok"] == "2" for r in a), a
if a != b:
    for x, y in zip(a, b):
        for k in x:
            if x[k] != y.get(k):
                print(f"{x['pipeline']} {k}: slurm {x[k]} local {y.get(k)}")
    sys.exit(1)
print(f"tables equal: {len(a)} rows x {len(a[0])} columns (times excluded)")
PY
grep -q '"type": "slurm"' "$work/slurm-results/m/manifest.json" || fail "the manifest does not name the SLURM executor"
python3 -c "
import json,sys; r=json.load(open('$work/slurm-results/m/slurm/submission-1/report.json'))
o=r['overhead']; print('SLURM overhead, submission to start: mean %.2f s, max %.2f s over %d tasks' % (o['submit_to_start_mean_s'], o['submit_to_start_max_s'], o['tasks_started']))"

# A rejected submission (no such partition): a clear message, no submission folder, runs kept.
cat > "$work/bad.yaml" <<YAML
$(matrix "$work/slurm-results" | sed 's/slurm: {poll_seconds: 1, time: "00:10:00"}/slurm: {partition: nosuchpartition}/')
YAML
rm -rf "$work/slurm-results/m/runs/tiny/perfect/rep-1"
if "$bench" run "$work/bad.yaml" --executor slurm --resume > "$work/bad.log" 2>&1; then fail "a submission to a missing partition succeeded"; fi
grep -q "sbatch rejected the job" "$work/bad.log" || { cat "$work/bad.log"; fail "no clear message for a rejected submission"; }
[ ! -e "$work/slurm-results/m/slurm/submission-2" ] && [ ! -e "$work/slurm-results/m/slurm/submission-2.partial" ] ||
  fail "a rejected submission left its folder"
[ -f "$work/slurm-results/m/runs/tiny/sfm/rep-0/metrics.json" ] || fail "a rejected submission lost a finished run"

# An unreachable controller: a clear message before anything is written.
sed "s/^SlurmctldPort=.*/SlurmctldPort=1/" "$work/cluster/slurm.conf" > "$work/dead.conf"
if SLURM_CONF=$work/dead.conf "$bench" run "$work/m-slurm.yaml" --executor slurm --resume > "$work/dead.log" 2>&1; then
  fail "a run against a dead controller succeeded"
fi
grep -q "SLURM controller does not answer" "$work/dead.log" || { cat "$work/dead.log"; fail "no clear message for a dead controller"; }

# The time limit: the sleeper is failed with SLURM's reason, the quick run is ok.
wait $limit_pid && fail "the time-limit matrix reported success" || true
python3 - "$work/results/limit/runs/tiny" <<'PY' || { cat "$work/limit.log"; fail "the killed task is not a failed run with its reason"; }
import json, sys
quick = json.load(open(sys.argv[1] + "/quick/rep-0/metrics.json"))
sleeper = json.load(open(sys.argv[1] + "/sleeper/rep-0/metrics.json"))
assert quick["status"] == "ok", quick
assert sleeper["status"] == "failed", sleeper
assert sleeper["error"].startswith("SLURM TIMEOUT"), sleeper["error"]
assert sleeper["slurm"]["state"] == "TIMEOUT", sleeper
print("time limit:", sleeper["error"])
PY
grep -q "sleeper" "$work/results/limit/summary.md" || fail "the failed run is missing from the tables"
# --resume resubmits the failed run only.
"$bench" run "$work/limit.yaml" --executor slurm --resume --dry-run > "$work/resume.txt"
grep -q -- "--array=0-0$" "$work/resume.txt" && grep -q "0: tiny / sleeper #0" "$work/resume.txt" ||
  { cat "$work/resume.txt"; fail "--resume does not resubmit exactly the failed run"; }
# bench collect rebuilds the same tables from the folders.
cp "$work/results/limit/summary.csv" "$work/before.csv"
"$bench" collect "$work/results/limit" > /dev/null 2>&1 || true
cmp -s "$work/before.csv" "$work/results/limit/summary.csv" || fail "bench collect changed the tables"
echo "PASS: SLURM executor end to end ($(python3 -c "print(round($(date +%s.%N) - $t0))") s)"
