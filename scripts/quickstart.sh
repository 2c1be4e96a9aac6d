#!/usr/bin/env bash
# Quick start 1: set up, build, and run the main job on data every Debian 12 machine has (the
# generated corridor and Debian's Castle-simu): four pipelines side by side, a summary on the
# terminal, the HTML report opened once in headless Chromium to check it.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
start=$(date +%s)
build/bench run configs/quickstart.yaml
echo "quickstart: the matrix took $(( $(date +%s) - start )) s"
if /usr/bin/python3 tests/browser/check_report.py results/quickstart/index.html results/quickstart/browser-check > results/quickstart/browser-check.json; then
  echo "quickstart: results/quickstart/index.html opened in headless Chromium without errors (screenshot: results/quickstart/browser-check/report.png)"
else
  echo "quickstart: the HTML report check failed, see results/quickstart/browser-check.json" >&2
  exit 1
fi
