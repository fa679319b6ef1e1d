#!/usr/bin/env bash
# Install, only when missing, the Debian packages nemamorph needs to build, test and plot.
# Idempotent: a second run installs nothing and exits 0.
set -euo pipefail

# valgrind: scripts/memcheck.sh (docs/robustness.md); clang-format-14: scripts/check-format.sh;
# binutils (readelf): the install test (tests/install); libjansson-dev: the sweep journal's reader;
# python3-jsonschema: the JSON summaries against docs/schemas (tests/cli/json_schema.py)
packages=(petsc-dev slepc-dev libhdf5-openmpi-dev libjansson-dev pkg-config cmake make gcc
  python3-h5py python3-matplotlib python3-numpy python3-jsonschema valgrind clang-format-14 binutils)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
