"""Turn the stdout and the GoogleTest JSON of the LAMMPS verification binaries into table rows.

The binaries (tests/verification/lammps_two_body_test.cpp, lammps_shaken_bed_test.cpp) print
their measured deviations; the tolerances below are the ones those tests assert.
tests/workflow/test_crosscheck_parse.py checks that they still match the C++ sources.
"""
import json
import re

# Tolerances asserted by the C++ tests (see the module docstring).
TWO_BODY_REL_TOL = 1e-10          # every quantity group, every two-body/wall case
SHAKEN_BED_DX_TOL_M = 1e-12       # max |dx| over steps 0-2000
SHAKEN_BED_DV_TOL_M_S = 1e-9      # max |dv| over steps 0-2000
SHAKEN_BED_STAT_TOL_SE = 3.5      # |mean difference| in pooled standard errors
ENERGY_REL_TOL = 0.03             # wall work and dissipated energy, relative to LAMMPS

TWO_BODY_QUANTITIES = ["x", "v", "omega", "f", "torque"]

_FLOAT = r"([-+0-9.eEinfa]+)"
_TWO_BODY = re.compile(
    r"^(\w+): rows (\d+)\s+rel dev x " + _FLOAT + r"\s+v " + _FLOAT + r"\s+omega " + _FLOAT
    + r"\s+f " + _FLOAT + r"\s+torque " + _FLOAT + r"\s*$")
_BED_TRAJ = re.compile(
    r"^(\w+), steps (\d+)-(\d+): max \|dx\| = " + _FLOAT + r" m, max \|dv\| = " + _FLOAT
    + r" m/s over (\d+) rows")
_BED_STAT = re.compile(
    r"^(\w+): vibro " + _FLOAT + r" \+- " + _FLOAT + r" \(std of (\d+) runs\), LAMMPS " + _FLOAT
    + r" \+- " + _FLOAT + r"; difference " + _FLOAT + r" standard errors")
_ENERGY = re.compile(
    r"^energy over " + _FLOAT + r" s: W_walls vibro " + _FLOAT + r" J, LAMMPS " + _FLOAT
    + r" J; dissipated vibro " + _FLOAT + r" J, LAMMPS " + _FLOAT + r" J")


def gtest_results(json_text):
    """{test name without the parameter prefix: passed?} from --gtest_output=json text."""
    data = json.loads(json_text)
    out = {}
    for suite in data.get("testsuites", []):
        for t in suite.get("testsuite", []):
            name = f"{suite['name']}.{t['name']}"
            out[name] = not t.get("failures") and t.get("result", "COMPLETED") == "COMPLETED"
    return out


def _passed(results, suffix):
    hits = [ok for name, ok in results.items() if name.endswith(suffix)]
    return bool(hits) and all(hits)


def _row(case, quantity, deviation, tolerance, unit, test_passed, detail=""):
    return {"case": case, "quantity": quantity, "deviation": float(deviation),
            "tolerance": float(tolerance), "unit": unit,
            "within_tolerance": bool(abs(float(deviation)) < float(tolerance)),
            "test_passed": bool(test_passed), "detail": detail}


def parse_two_body(stdout, results):
    rows = []
    for line in stdout.splitlines():
        m = _TWO_BODY.match(line.strip())
        if not m:
            continue
        case, n = m.group(1), int(m.group(2))
        ok = _passed(results, "/" + case)
        for q, v in zip(TWO_BODY_QUANTITIES, m.groups()[2:]):
            rows.append(_row(case, q, v, TWO_BODY_REL_TOL, "relative", ok, f"{n} rows"))
    return rows


def parse_shaken_bed(stdout, results):
    rows = []
    for line in stdout.splitlines():
        line = line.strip()
        m = _BED_TRAJ.match(line)
        if m:
            case, s0, s1, dx, dv, n = m.groups()
            ok = _passed(results, ".TrajectoryAgreesForFirst2000Steps")
            detail = f"steps {s0}-{s1}, {n} rows"
            rows.append(_row(case, "max_abs_dx", dx, SHAKEN_BED_DX_TOL_M, "m", ok, detail))
            rows.append(_row(case, "max_abs_dv", dv, SHAKEN_BED_DV_TOL_M_S, "m/s", ok, detail))
            continue
        m = _BED_STAT.match(line)
        if m:
            q, v, vs, nruns, l, ls, diff = m.groups()
            ok = _passed(results, ".StatisticsAgreeWithinRunToRunSpread")
            rows.append(_row("shaken_bed_500_statistics", q, abs(float(diff)),
                             SHAKEN_BED_STAT_TOL_SE, "standard errors", ok,
                             f"vibro {v} +- {vs} ({nruns} runs), LAMMPS {l} +- {ls}"))
            continue
        m = _ENERGY.match(line)
        if m:
            t, wv, wl, dv_, dl = (float(g) for g in m.groups())
            ok = _passed(results, ".EnergyBalanceClosesAndMatchesLammps")
            rows.append(_row("energy_shaken_bed", "wall_work", abs(wv - wl) / abs(wl),
                             ENERGY_REL_TOL, "relative", ok,
                             f"vibro {wv} J, LAMMPS {wl} J over {t} s"))
            rows.append(_row("energy_shaken_bed", "dissipated", abs(dv_ - dl) / abs(dl),
                             ENERGY_REL_TOL, "relative", ok,
                             f"vibro {dv_} J, LAMMPS {dl} J over {t} s"))
    return rows


PARSERS = {"two_body": parse_two_body, "shaken_bed": parse_shaken_bed}
