#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test (ctest). Tests that need ../shared skip with
# a message when it is absent. First the format check (scripts/check-format.sh: every C++ file as
# .clang-format says), then a short fuzz smoke of every parser (scripts/fuzz.sh; a finding fails
# the run), then the tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/check-format.sh
scripts/build.sh
scripts/fuzz.sh "${BENCH_FUZZ_SECONDS:-5}"
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 1200
