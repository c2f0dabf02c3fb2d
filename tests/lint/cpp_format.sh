#!/usr/bin/env bash
# Every C++ file of src/, tests/ and bench/ is formatted as .clang-format says (clang-format 14).
# Fix with: clang-format -i $(git ls-files '*.cpp' '*.hpp')
set -euo pipefail
cd "$(dirname "$0")/../.."
mapfile -t files < <(git ls-files -- 'src/*.cpp' 'src/*.hpp' 'tests/*.cpp' 'tests/*.hpp' 'bench/*.cpp' 'bench/*.hpp')
[ ${#files[@]} -gt 0 ] || { echo "cpp_format: no files found"; exit 1; }
if ! clang-format --dry-run --Werror "${files[@]}" 2>/tmp/cpp_format.$$; then
  grep -o '^[^:]*\.[ch]pp' /tmp/cpp_format.$$ | sort -u | sed 's/^/not formatted: /'
  rm -f /tmp/cpp_format.$$
  exit 1
fi
rm -f /tmp/cpp_format.$$
echo "cpp_format: ${#files[@]} files formatted"
