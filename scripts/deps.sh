#!/usr/bin/env bash
# Installs the Debian 12 packages chipdem needs, only those that are missing (needs root).
# slurm-wlm and munge are for the test that runs a study on a real Slurm (cli.slurm_study).
set -euo pipefail
packages=(cmake g++ make pkg-config libvtk9-dev libosmesa6-dev libeigen3-dev libcli11-dev
          libhdf5-dev libtomlplusplus-dev libgtest-dev libbenchmark-dev ffmpeg
          clang libclang-rt-14-dev slurm-wlm munge)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  # --no-install-recommends: a recommended package (paraview, via some VTK tools) would remove
  # libvtk9-dev, and the rest are not needed.
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
