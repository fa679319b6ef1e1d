#!/usr/bin/env bash
# Install what is missing (Debian packages), build nemamorph, run the default scene
# (the paper's Fig. 2c) and print its summary. Extra CMake arguments can be given in the
# environment variable NM_CMAKE_ARGS (.ci/run sets -DNM_WERROR=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
read -r -a extra_cmake_args <<<"${NM_CMAKE_ARGS:-}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "${extra_cmake_args[@]}"
cmake --build build -j"$(nproc)"
./build/nemamorph solve -options_file options/fig2c.opts
