#!/usr/bin/env bash
# The mutation check (#45): every mutation of tests/mutations.txt applied alone, rebuilt, its tests
# run, the source restored; killed / survived per mutation; exit 1 on a survivor (the nightly runs
# it). scripts/mutate.sh [NAME ...] runs only those. The tree must be built (scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x build/bench ] || scripts/build.sh
exec /usr/bin/python3 scripts/mutate.py "$@"
