#!/usr/bin/env bash
# The workflow tests (tests/workflow: dry runs of every scale, config schema, analysis helpers,
# output parsing, atomic outputs) with Debian's pytest, from the repository root. About 15 s.
# Usage: bash tests/cli/workflow_pytest.sh [PATH_TO_VIBRO]   (the argument is not needed)
set -uo pipefail
cd "$(dirname "$0")/../.."
/usr/bin/python3 -m pytest -q -p no:cacheprovider tests/workflow
exit $?
