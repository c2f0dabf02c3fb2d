# Why a claim fails at the seed's windows: a judgement per failing claim of claims.csv, written
# by hand (the target seed_windows does not write this file). The report's section "At the
# seed's windows" shows it beside the verdict (workflow/scripts/lib/seed_windows_report.py, the
# rules in lib/verdict_reasons.py):
#
#   CLAIM_ID:
#     reason: window | preparation | geometry | definition | unexplained
#     note: "one line: what was measured that points to this reason"
#
#   window       the seed's t0 / T are too short or too long for this quantity (a drift, an
#                error that the window sets);
#   preparation  how the bed was packed (compaction, packing seed) decides it;
#   geometry     the apparatus differs from the seed's (container, vane, lid);
#   definition   the quantity is defined or read differently from the seed (e.g. Gamma, w_d);
#   unexplained  none of these, as far as measured.
#
# A failing claim without an entry reads "unexplained". A reason outside the five, or an entry
# without a one-line note, is an error naming the claim; an entry for a claim id the table lacks
# is an error too; an entry for a claim that does not fail is printed as a stale-reason warning
# in the report and not shown. The rules of reference/claims.yaml do not change with these.
#
# 22 Dec 2026 (16 of 108 runs): no claim fails, so there is no entry.
{}
