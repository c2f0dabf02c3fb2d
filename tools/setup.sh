#!/usr/bin/env bash
# Installs what vibro needs (Debian 12 packages only) and builds it into build/.
# Idempotent and quiet when everything is present. Needs root (or sudo) only to install.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(build-essential cmake git pkg-config libeigen3-dev libhdf5-dev libyaml-cpp-dev
  libcli11-dev libboost-dev libssl-dev libgtest-dev googletest lammps snakemake python3-pandas
  python3-h5py python3-matplotlib python3-pil python3-scipy python3-pytest python3-yaml python3-jsonschema
  python3-pymbar python3-statsmodels flake8 clang-format clang-tidy
  texlive-latex-base texlive-latex-recommended texlive-fonts-recommended lmodern)
# TeX Live (~130 MB) is for results/<scale>/report/report.pdf (workflow rule `paper`).
[ -n "${VIBRO_EXTRA_PACKAGES:-}" ] && packages+=(${VIBRO_EXTRA_PACKAGES})

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_type=${VIBRO_BUILD_TYPE:-Release}
cmake_args=(-DCMAKE_BUILD_TYPE="$build_type")
[ "${CI:-}" = "true" ] && cmake_args+=(-DVIBRO_WERROR=ON)
mkdir -p build
cmake -S . -B build "${cmake_args[@]}" >build/.configure.log 2>&1 || { cat build/.configure.log; exit 1; }
cmake --build build -j"$(nproc)" >build/.build.log 2>&1 || { tail -60 build/.build.log; exit 1; }
