#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those that are missing.
# Called by the Makefile before every target; a no-op once everything is there.
# Usage: install_deps.sh [fuzz|slurm]   (fuzz: also clang and its libFuzzer runtime, for
# make fuzz; slurm: also a one-node Slurm and munge, for make slurm-check)
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev libopencv-dev libpng-dev libgif-dev libfmt-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3-matplotlib python3-markdown
)
if [ "${1:-}" = fuzz ]; then
  packages+=(clang libclang-rt-14-dev)  # Debian 12: clang 14, libclang_rt.fuzzer in -rt-14-dev
fi
if [ "${1:-}" = slurm ]; then
  packages+=(slurmctld slurmd slurm-client munge)  # Debian 12: Slurm 22.05
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  SUDO=sudo
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
