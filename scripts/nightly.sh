#!/usr/bin/env bash
# Nightly: set up, build, run the full matrix (configs/nightly.yaml), write the report and figures,
# and gate against the committed baseline (results/baseline/summary.json). Exits non-zero when a
# cell regresses beyond tolerance or a run that used to succeed fails. Without a baseline it writes
# one (results/baseline/summary.json) for a person to review and commit.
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
build/bench run configs/nightly.yaml --resume || true   # failed cells are in the tables and the gate
end=$(date +%s)
echo "nightly matrix: $((end - start)) s"
build/bench report results/nightly --format md --figures results/nightly/figures > results/nightly/report.md
build/bench report results/nightly --format latex > results/nightly/report.tex
if [ ! -f results/baseline/summary.json ]; then
  mkdir -p results/baseline
  cp results/nightly/summary.json results/baseline/summary.json
  echo "no baseline yet: wrote results/baseline/summary.json (review and commit it)"
  exit 0
fi
status=0
build/bench compare results/baseline/summary.json results/nightly --tol-accuracy "${TOL_ACCURACY:-15%}" --tol-time "${TOL_TIME:-50%}" \
  | tee results/nightly/gate.md || status=1
# The tests must catch a wrong published figure: every mutation of tests/mutations.txt killed
# (docs/reliability.md, "Mutation check"); a survivor fails the night.
scripts/mutate.sh | tee results/nightly/mutations.txt || status=1
exit $status
