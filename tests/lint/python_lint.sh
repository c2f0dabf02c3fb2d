#!/bin/bash
# Lint of the repository's Python: flake8 (configured in .flake8 at the root: 100 columns, as
# the C++ style) on the Python files of workflow/, tests/ and tools/, and `snakemake --lint` on
# the workflow. Exits 1 on any flake8 finding and on any `snakemake --lint` message not listed,
# with its reason, in tests/lint/snakemake_lint_accepted.txt; and no function of workflow/scripts
# over 80 lines without a '# long:' reason (tests/lint/python_function_size.py).
#   tests/lint/python_lint.sh            (from anywhere; ctest -L lint runs it)
set -u
cd "$(dirname "$0")/../.." || exit 2
status=0

if [ -x /usr/bin/flake8 ]; then FLAKE8=(/usr/bin/flake8); else FLAKE8=(/usr/bin/python3 -m flake8); fi
echo "python_lint: ${FLAKE8[*]} workflow tests tools"
if ! "${FLAKE8[@]}" workflow tests tools; then
    echo "python_lint: flake8 found the problems above" >&2
    status=1
fi

SNAKEMAKE=${SNAKEMAKE:-/usr/bin/snakemake}
echo "python_lint: $SNAKEMAKE -s workflow/Snakefile --lint"
out=$("$SNAKEMAKE" -s workflow/Snakefile --lint 2>&1)
rc=$?
if ! grep -q "^Lints for" <<<"$out"; then
    if [ $rc -ne 0 ]; then
        echo "$out" >&2
        echo "python_lint: snakemake --lint failed (exit $rc) without printing lints" >&2
        status=1
    fi
else
    accepted=$(grep -v '^#' tests/lint/snakemake_lint_accepted.txt | sed '/^$/d')
    # Each message as "KIND" and as "rule NAME: KIND" (an entry of the second form accepts it for
    # that rule only).
    messages=$(awk '/^Lints for rule /{rule=$4; next} /^Lints for /{rule=""; next}
                    /^ *\* .*:$/{k=$0; sub(/^ *\* /, "", k); sub(/:$/, "", k);
                                  print (rule == "" ? k : "rule " rule ": " k)}' <<<"$out")
    new=$(while IFS= read -r m; do
            [ -z "$m" ] && continue
            kind=${m#rule *: }
            grep -qxF -- "$m" <<<"$accepted" || grep -qxF -- "$kind" <<<"$accepted" || echo "$m"
          done <<<"$messages" | sort -u)
    n=$(grep -c . <<<"$messages")
    if [ -n "$new" ]; then
        echo "$out" >&2
        echo "python_lint: snakemake --lint messages not accepted in" \
             "tests/lint/snakemake_lint_accepted.txt:" >&2
        echo "$new" | sed 's/^/  /' >&2
        status=1
    else
        echo "python_lint: snakemake --lint: $n messages, all of accepted kinds" \
             "(tests/lint/snakemake_lint_accepted.txt)"
    fi
fi
# No function of the workflow's scripts over 80 lines without a '# long:' reason (and the
# check's own self-test: a planted 90-line function must be reported).
if ! /usr/bin/python3 tests/lint/python_function_size.py --self-test ||
   ! /usr/bin/python3 tests/lint/python_function_size.py; then
    echo "python_lint: a workflow script's function is over 80 lines (above)" >&2
    status=1
fi
[ $status -eq 0 ] && echo "python_lint: clean"
exit $status
