#!/usr/bin/env bash
# No function in src/ over 120 lines (clang-tidy readability-function-size, .clang-tidy), unless
# it carries NOLINT(readability-function-size) with a comment saying why.
# Usage: function_size.sh BUILD_DIR (a build with compile_commands.json).
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build}
[ -f "$build/compile_commands.json" ] || { echo "function_size: no $build/compile_commands.json"; exit 1; }
mapfile -t files < <(git ls-files -- 'src/*.cpp')
# Two processes: clang-tidy parses each file with Eigen and HDF5 (a few seconds a file). The
# compiler's own warnings are off (-w): a CI build's -Werror would turn clang's view of GCC-only
# code (its pragmas, say) into errors that are not this check's business.
printf '%s\n' "${files[@]}" | xargs -P "$(nproc)" -n 8 clang-tidy -p "$build" --quiet \
  --extra-arg=-w 2>/dev/null \
  | grep -E 'warning|error' > /tmp/function_size.$$ || true
if [ -s /tmp/function_size.$$ ]; then
  cat /tmp/function_size.$$; rm -f /tmp/function_size.$$; exit 1
fi
rm -f /tmp/function_size.$$
echo "function_size: ${#files[@]} files, no function over 120 lines"
