#!/usr/bin/env bash
# Quick start 2: set up, build, and run every test (ctest). Tests that need ../shared skip with
# a message when it is absent.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 1200
