"""Parsing the verification binaries' output, and the tolerances against the C++ sources."""
import json
import re

import pytest

from lib import crosscheck as cp
from conftest import REPO

TWO_BODY_OUT = """Running main() from ./googletest/src/gtest_main.cc
[ RUN      ] References/LammpsTwoBody.TrajectoryMatchesLammps/head_on_slow
head_on_slow: rows 2202  rel dev x 0  v 7.15573e-16  omega 0  f 4.29973e-16  torque 0
[       OK ] References/LammpsTwoBody.TrajectoryMatchesLammps/head_on_slow (10 ms)
wall_cone_moving: rows 3601  rel dev x 6.75906e-16  v 4.62456e-13  omega 6.63458e-13  f 4.18271e-12  torque 5.21782e-12
"""
BED_OUT = """shaken_bed_500, steps 0-2000: max |dx| = 4.10089e-15 m, max |dv| = 1.90283e-12 m/s over 10500 rows
ke_trans_per_grain: vibro 5.95252e-07 +- 4.85724e-09 (std of 5 runs), LAMMPS 6.01957e-07 +- 2.31379e-09; difference -2.78684 standard errors
walls: vibro 53.171 +- 1.07467 (std of 5 runs), LAMMPS 53.2122 +- 1.11091; difference -0.0596011 standard errors
energy over 0.2 s: W_walls vibro 0.0145094 J, LAMMPS 0.0142964 J; dissipated vibro 0.0147188 J, LAMMPS 0.0145191 J; gravity work vs -dPE: 0.000734104 vs 0.000734104
"""


def gtest_json(tests):
    suites = {}
    for full, ok in tests.items():
        suite, name = full.split(".", 1)
        t = {"name": name, "status": "RUN", "result": "COMPLETED"}
        if not ok:
            t["failures"] = [{"failure": "boom", "type": ""}]
        suites.setdefault(suite, []).append(t)
    return json.dumps({"testsuites": [{"name": s, "testsuite": ts} for s, ts in suites.items()]})


def test_two_body_rows():
    res = cp.gtest_results(gtest_json({
        "References/LammpsTwoBody.TrajectoryMatchesLammps/head_on_slow": True,
        "References/LammpsTwoBody.TrajectoryMatchesLammps/wall_cone_moving": False}))
    rows = cp.parse_two_body(TWO_BODY_OUT, res)
    assert len(rows) == 10
    by = {(r["case"], r["quantity"]): r for r in rows}
    assert by[("head_on_slow", "v")]["deviation"] == pytest.approx(7.15573e-16)
    assert by[("head_on_slow", "x")]["deviation"] == 0.0
    assert by[("head_on_slow", "x")]["tolerance"] == 1e-10
    assert by[("head_on_slow", "x")]["test_passed"]
    assert not by[("wall_cone_moving", "f")]["test_passed"]
    assert by[("wall_cone_moving", "torque")]["within_tolerance"]


def test_shaken_bed_rows():
    res = cp.gtest_results(gtest_json({
        "LammpsShakenBed.TrajectoryAgreesForFirst2000Steps": True,
        "LammpsShakenBed.StatisticsAgreeWithinRunToRunSpread": True,
        "LammpsShakenBed.EnergyBalanceClosesAndMatchesLammps": True}))
    rows = {(r["case"], r["quantity"]): r for r in cp.parse_shaken_bed(BED_OUT, res)}
    assert rows[("shaken_bed_500", "max_abs_dx")]["deviation"] == pytest.approx(4.10089e-15)
    assert rows[("shaken_bed_500", "max_abs_dv")]["unit"] == "m/s"
    stat = rows[("shaken_bed_500_statistics", "ke_trans_per_grain")]
    assert stat["deviation"] == pytest.approx(2.78684) and stat["within_tolerance"]
    e = rows[("energy_shaken_bed", "wall_work")]
    assert e["deviation"] == pytest.approx((0.0145094 - 0.0142964) / 0.0142964)
    assert all(r["test_passed"] for r in rows.values())


def test_out_of_tolerance_is_flagged():
    out = "head_on_mid: rows 10  rel dev x 3e-9  v 0  omega 0  f 0  torque 0"
    (x, *_), = [cp.parse_two_body(out, {})]
    assert not x["within_tolerance"] and not x["test_passed"]   # no JSON entry: not passed


def test_tolerances_match_the_cpp_tests():
    two = (REPO / "tests/verification/lammps_two_body_test.cpp").read_text()
    tols = {float(t) for t in re.findall(r'Case\{"\w+",\s*([0-9.eE+-]+)\}', two)}
    assert tols == {cp.TWO_BODY_REL_TOL}
    bed = (REPO / "tests/verification/lammps_shaken_bed_test.cpp").read_text()
    assert re.search(r"EXPECT_LT\(max_dx,\s*1e-12\)", bed) and cp.SHAKEN_BED_DX_TOL_M == 1e-12
    assert re.search(r"EXPECT_LT\(max_dv,\s*1e-9\)", bed) and cp.SHAKEN_BED_DV_TOL_M_S == 1e-9
    assert re.search(r"3\.5 \* se", bed) and cp.SHAKEN_BED_STAT_TOL_SE == 3.5
    assert len(re.findall(r"0\.03 \* lammps_[wd]", bed)) == 2 and cp.ENERGY_REL_TOL == 0.03
