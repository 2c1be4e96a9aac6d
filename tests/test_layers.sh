#!/usr/bin/env bash
# The layer checks (scripts/check-layers.py) and the architecture picture (scripts/architecture.py)
# pass on the tree, and fail on a scratch copy where a light library reaches a heavy one: the report
# including the dataset images' header (OpenCV), and then linking that library.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
python3 "$src/scripts/check-layers.py"
python3 "$src/scripts/architecture.py" --check "$src/docs/architecture.md"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp -r "$src/CMakeLists.txt" "$src/cmake" "$src/src" "$src/datasets" "$src/pipelines" "$src/scripts" "$src/docs" "$tmp/"
# check-layers on the scratch copy must fail, saying $2 ("passed $1" when it does not).
refused() {
  local out
  if out="$(BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/check-layers.py")"; then
    echo "FAIL: check-layers passed $1"; exit 1
  fi
  grep -qF "$2" <<<"$out" || { echo "FAIL: check-layers said: $out"; exit 1; }
}
sed -i '1i #include "datasets/images.h"' "$tmp/src/report/report_model.cc"
refused "a report that includes datasets/images.h" \
  "src/report/report_model.cc:1: includes datasets/images.h, but bench_report (src/report) does not link bench_datasets"
# A header without a .cc belongs to the lowest library of its folder that links what it includes:
# the mapper's header (it includes the body's headers) is the body's, not its options' base's.
cp "$tmp/src/sfm/incremental_options.cc" "$tmp/options.cc"
sed -i '1i #include "src/sfm/incremental.h"' "$tmp/src/sfm/incremental_options.cc"
refused "the mapper's options including the mapper" \
  "src/sfm/incremental_options.cc:1: includes src/sfm/incremental.h, but bench_sfm_options (src/sfm) does not link bench_sfm"
cp "$tmp/options.cc" "$tmp/src/sfm/incremental_options.cc"
sed -i 's/target_link_libraries(bench_report PUBLIC bench_dataset_spec/target_link_libraries(bench_report PUBLIC bench_datasets/' "$tmp/CMakeLists.txt"
BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/check-layers.py" >/dev/null
if out="$(BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/architecture.py" --check "$tmp/docs/architecture.md")"; then
  echo "FAIL: architecture.py passed a bench linking OpenCV through the report"; exit 1
fi
grep -q "the bench executable links a heavy library" <<<"$out" || { echo "FAIL: architecture.py said: $out"; exit 1; }
echo "layers: the tree passes; a report reaching the images and a base reaching its body are refused"
