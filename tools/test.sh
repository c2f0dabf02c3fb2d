#!/usr/bin/env bash
# Installs, builds and runs the whole test suite (the README's second command; CI runs it).
# Not in it: the SLURM test (ctest label `slurm`: a private single-node cluster on this machine,
# the smoke scale submitted through it, a job cancelled and resumed; as root; 637 s, and 405 s
# on a clean clone of 69c714c, on the 2-core Debian 12 VM shared with background DEM runs,
# 2026-12-15; workflow/README.md, "SLURM"),
# which is run by hand:
#   ctest --test-dir build -L slurm --output-on-failure
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/setup.sh
ctest --test-dir build --output-on-failure -j"$(nproc)" -LE '^slurm$' "$@"
