#!/usr/bin/env bash
# The layer checks (scripts/check-layers.py) and the architecture picture (scripts/architecture.py)
# pass on the tree, and fail on a scratch copy where a light library reaches a heavy one: the report
# including a dataset loader's header, and then linking the loaders' library.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
python3 "$src/scripts/check-layers.py"
python3 "$src/scripts/architecture.py" --check "$src/docs/architecture.md"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cp -r "$src/CMakeLists.txt" "$src/cmake" "$src/src" "$src/datasets" "$src/pipelines" "$src/scripts" "$src/docs" "$tmp/"
sed -i '1i #include "datasets/dataset.h"' "$tmp/src/report/report_model.cc"
if out="$(BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/check-layers.py")"; then
  echo "FAIL: check-layers passed a report that includes datasets/dataset.h"; exit 1
fi
grep -q "src/report/report_model.cc:1: includes datasets/dataset.h, but bench_report (src/report) does not link bench_datasets" <<<"$out" ||
  { echo "FAIL: check-layers said: $out"; exit 1; }
sed -i 's/target_link_libraries(bench_report PUBLIC bench_dataset_spec/target_link_libraries(bench_report PUBLIC bench_datasets/' "$tmp/CMakeLists.txt"
BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/check-layers.py" >/dev/null
if out="$(BENCH_SOURCE_ROOT="$tmp" python3 "$tmp/scripts/architecture.py" --check "$tmp/docs/architecture.md")"; then
  echo "FAIL: architecture.py passed a bench linking OpenCV through the report"; exit 1
fi
grep -q "the bench executable links a heavy library" <<<"$out" || { echo "FAIL: architecture.py said: $out"; exit 1; }
echo "layers: the tree passes; a report reaching the loaders is refused by both checks"
