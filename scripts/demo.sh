#!/usr/bin/env bash
# One command from a fresh Debian machine to a simulated paper case 1: installs what is
# missing, builds formsim, runs scenarios/paper/case1.toml and prints its summary.
# Outputs land in runs/paper-case1/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFORMSIM_BUILD_TESTS=OFF -DFORMSIM_BUILD_BENCH=OFF >/dev/null
cmake --build build --target formsim -j"$(nproc)"
build/app/formsim run scenarios/paper/case1.toml --out runs/paper-case1 "$@"
