#!/usr/bin/env bash
# Installs every Debian 12 package the project needs. Idempotent: packages already present are
# skipped, so CI and fresh machines run it every time at little cost.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libceres-dev libopencv-dev libopencv-contrib-dev
  libflann-dev libpcl-dev libvisp-dev visp-images-data
  libyaml-cpp-dev nlohmann-json3-dev libgeographiclib-dev
  libgtest-dev libgmock-dev
  colmap cloudcompare
  slurmctld slurmd slurm-client munge
  python3 python3-matplotlib python3-numpy python3-dev python3-pandas python3-pytest python3-yaml pybind11-dev
  libopen3d-dev
  clang libclang-rt-14-dev clang-format lld
  chromium fonts-dejavu-core
  texlive-latex-base texlive-latex-extra
  libcurl4-openssl-dev libarchive-dev libssl-dev libsqlite3-dev
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
