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

# The build's full output goes to build/.build.log; on the terminal, one line as the build
# passes each 10 % of its progress counter (make's "[ 42%]", Ninja's "[12/345]") with the time
# since the build started, and a last line with the total; on failure, the log's last 60 lines
# and exit 1. Nothing is printed when nothing needs building (no compile or link step).
progress_lines() {
  local log=$1 next=10 worked=0 pct line
  : >"$log"
  while IFS= read -r line; do
    printf '%s\n' "$line" >>"$log"
    case "$line" in *"Building "*|*"Linking "*) ;; *) continue;; esac
    if [ $worked -eq 0 ]; then
      worked=1
      echo "setup: building vibro and its tests (full log: $log)"
    fi
    pct=
    if [[ $line =~ ^\[\ *([0-9]+)%\] ]]; then
      pct=${BASH_REMATCH[1]}
    elif [[ $line =~ ^\[([0-9]+)/([0-9]+)\] ]] && [ "${BASH_REMATCH[2]}" -gt 0 ]; then
      pct=$((100 * BASH_REMATCH[1] / BASH_REMATCH[2]))
    fi
    [ -n "$pct" ] || continue
    if [ "$pct" -ge "$next" ] && [ "$next" -le 100 ]; then
      echo "setup: build ${pct}% after $(elapsed)"
      next=$(( (pct / 10 + 1) * 10 ))
    fi
  done
}
elapsed() {
  local s=$((SECONDS - build_start))
  if [ $s -ge 60 ]; then echo "$((s / 60)) min $((s % 60)) s"; else echo "$s s"; fi
}
build_start=$SECONDS
status=(0 0)
cmake --build build -j"$(nproc)" 2>&1 | progress_lines build/.build.log || status=("${PIPESTATUS[@]}")
if [ "${status[0]}" -ne 0 ]; then
  echo "setup: build failed (exit ${status[0]}) after $(elapsed); the last 60 lines of build/.build.log:" >&2
  tail -60 build/.build.log >&2
  exit 1
fi
[ "${status[1]}" -eq 0 ] || { echo "setup: could not write build/.build.log" >&2; exit 1; }
if grep -qE '^\[.*\] (Building|Linking) ' build/.build.log; then
  echo "setup: build finished in $(elapsed)"
fi
