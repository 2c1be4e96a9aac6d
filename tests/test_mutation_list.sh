#!/usr/bin/env bash
# tests/mutations.txt stays true to the tree (scripts/mutate.py --check): a moved file, a rewritten
# line or a renamed test executable breaks it here, not in the nightly. And the check refuses a list
# with such an entry.
set -euo pipefail
src="$(cd "$(dirname "$0")/.." && pwd)"
python3 "$src/scripts/mutate.py" --check
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
cat > "$tmp/list.txt" <<'LIST'
[moved-file]
file: src/report/metric_defs.cc
from: x
to: y
tests: test_runner
[rewritten-line]
file: src/core/evaluate_steps.cc
from: this line is not in the file
to: y
tests: test_evaluate_steps
[no-such-test]
file: src/core/evaluate_steps.cc
from: const std::size_t last = e.translation.size() - 1;
to: const std::size_t last = 0;
tests: test_nothing
LIST
if out="$(BENCH_MUTATIONS="$tmp/list.txt" python3 "$src/scripts/mutate.py" --check)"; then
  echo "FAIL: a broken list passed"; exit 1
fi
for want in "src/report/metric_defs.cc does not exist" "occurs 0 times" "test_nothing is not a test executable"; do
  grep -q "$want" <<<"$out" || { echo "FAIL: no '$want' in: $out"; exit 1; }
done
echo "mutation_list: the list is true to the tree; a broken one is refused"
