#!/usr/bin/env bash
# Install what is missing (Debian packages), build nemamorph, run the default scene
# (the paper's Fig. 2c) and print its summary.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/nemamorph solve -options_file options/fig2c.opts
