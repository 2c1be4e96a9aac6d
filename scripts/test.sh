#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test (ctest). Tests that need ../shared skip with
# a message when it is absent. First the format check (scripts/check-format.sh: every C++ file as
# .clang-format says), then a short fuzz smoke of every parser (scripts/fuzz.sh; a finding fails
# the run), then the tests; at the end, which tests were skipped and why.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/check-format.sh
scripts/build.sh
scripts/fuzz.sh "${BENCH_FUZZ_SECONDS:-5}"
cd build
status=0
ctest --output-on-failure -j "$(nproc)" --timeout 1200 || status=$?
# What was not checked here, and how to get it checked (the message each test gave).
/usr/bin/python3 - Testing/Temporary/LastTest.log <<'PY' || true
import re, sys
skips, name, lines = {}, None, open(sys.argv[1], errors="replace").read().split("\n")
for i, line in enumerate(lines):
    m = re.match(r"^\d+/\d+ Test: (\S+)", line)
    if m:
        name = m.group(1)
    elif line.endswith(": Skipped") and i + 1 < len(lines) and name:
        skips.setdefault(lines[i + 1].strip(), []).append(name)
if skips:
    print("test: skipped (not checked on this machine), with what each test said:")
    for why, names in sorted(skips.items()):
        print("  %d test(s): %s (%s%s)" % (len(names), why, ", ".join(names[:3]), ", ..." if len(names) > 3 else ""))
else:
    print("test: nothing skipped")
PY
exit $status
