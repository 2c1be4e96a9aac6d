#!/usr/bin/env bash
# Quick start 1: set up, build, and run the main job on the embedded synthetic dataset.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
build/bench run configs/quickstart.yaml
echo "tables: results/quickstart/summary.md"
