"""Writes the claims table: verify_claims.py CLAIMS.yaml RESULTS_DIR OUT.csv"""
import os
import sys

import yaml

from lib.claims import evaluate

claims_file, results_dir, out = sys.argv[1:4]
table = evaluate(yaml.safe_load(open(claims_file))["claims"], results_dir)
table.to_csv(out + ".partial", index=False)
os.replace(out + ".partial", out)
print(table[["claim", "verdict", "measured"]].to_string(index=False))
