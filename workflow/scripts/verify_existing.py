"""The `verify` target: the claims evaluated on the tables that exist now, nothing run.

    verify_existing.py CLAIMS.yaml RESULTS_DIR OUT.csv --hint TEXT

Writes the claims table (claims.evaluate, the same as the full `claims` rule) to OUT.csv, prints
every verdict, then the claims that lack data with what is missing, and TEXT (how to make the
missing tables) when any does.
"""
import argparse
import os
import sys

import yaml

from lib.claims import INSUFFICIENT, evaluate
from lib.wfio import write_csv_atomic


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("claims")
    p.add_argument("results")
    p.add_argument("out")
    p.add_argument("--hint", default="")
    a = p.parse_args(argv)
    table = evaluate(yaml.safe_load(open(a.claims))["claims"], a.results)
    os.makedirs(os.path.dirname(os.path.abspath(a.out)), exist_ok=True)
    write_csv_atomic(table, a.out)
    print(table[["claim", "verdict", "measured"]].to_string(index=False))
    lack = table[table["verdict"] == INSUFFICIENT]
    print(f"verify: {len(table) - len(lack)} of {len(table)} claims evaluated from the tables "
          f"in {a.results}; {len(lack)} lack data" + (":" if len(lack) else ""))
    for claim, measured in zip(lack["claim"], lack["measured"]):
        print(f"  {claim}: {measured}")
    if len(lack) and a.hint:
        print(a.hint)
    print(f"verify: table written to {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
