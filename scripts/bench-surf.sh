#!/usr/bin/env bash
# Benchmark: in-house SURF against OpenCV's SIFT on the same consecutive Strecha pairs (time per
# image, verified matches), at half resolution by default. Needs ../shared (or BENCH_SHARED_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
shared=${BENCH_SHARED_DIR:-../shared}
for set in fountain-P11 Herz-Jesus-P8 entry-P10; do
  echo "== $set"
  build/bench features-compare --type strecha --path "$shared/datasets/strecha/$set" --resize "${RESIZE:-0.5}" --pairs 5
done
