#!/usr/bin/env bash
# Every config the project ships (configs/*.yaml) loads and checks: `bench run --dry-run` reads it
# as a run would (every key, range and combination of options, the sweeps expanded) and plans its
# runs without running one. A config whose datasets are in ../shared (BENCH_SHARED_DIR) is skipped
# with a message when that folder is absent; configs/nightly.yaml names catalogue entries that must
# be fetched first and is planned by test_fetch (Fetch.NightlyDatasetsThroughAnHttpMirror) instead.
#   tests/test_configs.sh BENCH_EXE
set -euo pipefail
bench=${1:?usage: $0 BENCH_EXE}
root=$(cd "$(dirname "$0")/.." && pwd)
shared=${BENCH_SHARED_DIR:-$root/../shared}
checked=0 failed=0
for cfg in "$root"/configs/*.yaml; do
  name=${cfg#"$root"/}
  [ "$name" = configs/nightly.yaml ] && continue
  if out=$(cd "$root" && BENCH_SHARED_DIR=$shared "$bench" run "$cfg" --dry-run 2>&1); then
    runs=$(grep -c '^\[' <<<"$out" || true)
    if [ "$runs" -eq 0 ]; then
      echo "FAIL: $name plans no run"; failed=$((failed + 1))
    else
      echo "ok: $name ($runs runs planned)"; checked=$((checked + 1))
    fi
  elif [ ! -d "$shared/datasets" ] && grep -q "does not exist" <<<"$out"; then
    echo "SKIP: $name needs $shared/datasets (set BENCH_SHARED_DIR): $out"
  else
    echo "FAIL: $name: $out"; failed=$((failed + 1))
  fi
done
echo "$checked configs checked, $failed failed"
[ "$failed" -eq 0 ] && [ "$checked" -gt 0 ]
