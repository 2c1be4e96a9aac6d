#!/usr/bin/env bash
# Nightly: set up, build, run the full matrix (configs/nightly.yaml), write the report, the figures
# and the history, and gate against the committed baseline (results/baseline/summary.json) with the
# noise each cell showed over its last nights. Exits non-zero when a cell regresses beyond both the
# tolerance and its noise or a run that used to succeed fails; prints the `bench bisect` command
# for a regressed cell whose pipeline is deterministic. Without a baseline it writes one
# (results/baseline/summary.json) for a person to review and commit.
#
# The results database ($BENCH_DB, default results/db/bench.db; the workflow keeps it between
# nights in its cache) records every night's runs: the history, the gate's noise and the reused
# reference runs (configs/nightly.yaml's `reuse: true`) come from it (docs/history.md).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
# The real datasets: from the cache ($BENCH_DATA_DIR, kept between runs by the workflow), else
# from a mirror (../shared on the project's own machines), else downloaded and verified.
if [ -z "${BENCH_DATA_MIRROR:-}" ] && [ -d "${BENCH_SHARED_DIR:-../shared}/datasets" ]; then
  export BENCH_DATA_MIRROR="$(cd "${BENCH_SHARED_DIR:-../shared}/datasets" && pwd)"
fi
build/bench data fetch --config configs/nightly.yaml
start=$(date +%s)
db=${BENCH_DB:-results/db/bench.db}
mkdir -p "$(dirname "$db")"
build/bench run configs/nightly.yaml --resume --db "$db" || true   # failed cells are in the tables and the gate
end=$(date +%s)
echo "nightly matrix: $((end - start)) s"
build/bench report results/nightly --format md --figures results/nightly/figures > results/nightly/report.md
build/bench report results/nightly --format latex > results/nightly/report.tex
build/bench history --db "$db" --html results/nightly/history.html
build/bench history --db "$db" > results/nightly/history.txt
if [ ! -f results/baseline/summary.json ]; then
  mkdir -p results/baseline
  cp results/nightly/summary.json results/baseline/summary.json
  echo "no baseline yet: wrote results/baseline/summary.json (review and commit it)"
  exit 0
fi
status=0
gate=0
build/bench compare results/baseline/summary.json results/nightly --db "$db" --tol-accuracy "${TOL_ACCURACY:-15%}" \
  --tol-time "${TOL_TIME:-50%}" > results/nightly/gate.md || gate=$?
cat results/nightly/gate.md
if [ "$gate" -ne 0 ]; then
  status=1
  # A regressed cell of a deterministic pipeline (the in-house ones: the same trajectory at any
  # thread count, tests/test_determinism.cc) can be bisected from the night before this one. COLMAP's cells are not deterministic (reused by identity instead).
  now=$(build/bench --version | sed -n 's/^bench [^ ]* (\(.*\))$/\1/p')
  grep -F '**REGRESSION**' results/nightly/gate.md | awk -F'|' '{gsub(/ /, "", $2); gsub(/ /, "", $3); print $2 "/" $3}' | sort -u |
    while read -r cell; do
      case "${cell#*/}" in colmap* | vsfm* | external*) continue ;; esac
      good=$(build/bench db query history --cell "$cell" --csv --db "$db" | awk -F, 'NR > 1 {print $2}' | tail -n 2 | head -n 1)
      [ -n "$good" ] && [ "$good" != "${now%-dirty}" ] || continue
      echo "to find the commit: bench bisect --good ${good%-dirty} --bad ${now%-dirty} --config configs/nightly.yaml --cell $cell --repeats 1"
    done | tee results/nightly/bisect.txt
fi
# The tests must catch a wrong published figure: every mutation of tests/mutations.txt killed
# (docs/reliability.md, "Mutation check"); a survivor fails the night.
scripts/mutate.sh | tee results/nightly/mutations.txt || status=1
exit $status
