#!/usr/bin/env bash
# Benchmark: the HTML report of a large matrix opened in headless Chromium. Copies the runs of a
# real results folder (default: the quick start's) into a matrix of N runs (datasets x
# pipelines x repeats), writes its index.html with `bench summary`, and prints the page's size and
# its load time in the browser against the original folder's page, measured in one run.
# Target: a 300-run page loads in under 2 s here.
# Usage: scripts/bench-report.sh [RESULTS_DIR] [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
src=${1:-results/quickstart}
n=${2:-300}
[ -x build/bench ] || scripts/build.sh
[ -d "$src/runs" ] || { echo "bench-report: no runs in $src (run bench run configs/quickstart.yaml first)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
mapfile -t runs < <(find "$src/runs" -mindepth 3 -maxdepth 3 -type d -name 'rep-*' | sort)
[ ${#runs[@]} -gt 0 ] || { echo "bench-report: no run folders in $src/runs" >&2; exit 2; }
# N runs: 10 pipelines x 3 repeats per dataset, each a copy of one real run (its small files).
for ((i = 0; i < n; i++)); do
  from=${runs[$((i % ${#runs[@]}))]}
  to="$dir/big/runs/d$((i / 30))/p$(((i / 3) % 10))/rep-$((i % 3))"
  mkdir -p "$to"
  for f in metrics.json timing.json log.txt trajectory_aligned.txt groundtruth_matched.txt versions.json; do
    [ -f "$from/$f" ] && cp "$from/$f" "$to/"
  done
done
build/bench summary "$dir/big" > /dev/null
build/bench summary "$src" > /dev/null
load() { /usr/bin/python3 tests/browser/check_report.py "$1" "$dir/shot" | /usr/bin/python3 -c "import json,sys; j=json.load(sys.stdin); print(j['timing_ms']['load'], j['load_wall_ms'], len(j['failures']))"; }
read -r small small_wall small_fail < <(load "$src/index.html")
read -r big big_wall big_fail < <(load "$dir/big/index.html")
printf 'page of %s (%d runs): %s KB, load %.0f ms (%s check failures)\n' "$src" "${#runs[@]}" "$(( $(stat -c %s "$src/index.html") / 1024 ))" "$small" "$small_fail"
printf 'page of %d runs: %s KB, load %.0f ms (%s check failures)\n' "$n" "$(( $(stat -c %s "$dir/big/index.html") / 1024 ))" "$big" "$big_fail"
/usr/bin/python3 -c "import sys; print(f'ratio {float(sys.argv[2])/float(sys.argv[1]):.2f}x the small page (target: the {sys.argv[3]}-run page under 2000 ms)')" "$small" "$big" "$n"
