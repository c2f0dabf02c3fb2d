#!/usr/bin/env bash
# Installs, builds and runs vibro's main job (the README's first command).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
mkdir -p results
./build/vibro dem examples/shaken_bed.yaml --out results/shaken_bed.h5
