#!/usr/bin/env python3
"""Run one LAMMPS cross-check case and rewrite reference/lammps/<case>/.

usage: lammps_run.py CASE [--lmp lmp]      (run from the repository root)

For every LAMMPS run of the case the template workflow/lammps/<template>.in is
expanded (its `include parts/...` lines inlined) into reference/lammps/<case>/,
lmp is run on that expanded file from the repository root with the raw output
going to build/lammps_raw/<case>/<run>/, and the case-family reducer in
lammps_reduce.py turns the raw output into the small CSV/YAML files.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import lammps_reduce  # noqa: E402

TEMPLATES = Path("workflow/lammps")
REFERENCE = Path("reference/lammps")
RAW = Path("build/lammps_raw")

SMALL = ["head_on_slow", "head_on_mid", "head_on_fast", "oblique_sliding", "oblique_sticking",
         "wall_plane_static", "wall_plane_moving", "wall_cylinder_static",
         "wall_cylinder_moving", "wall_cone_static", "wall_cone_moving"]

# case -> list of runs: (run name, template, expanded input name, extra -var pairs)
BED_DATA = str(REFERENCE / "shaken_bed_500" / "initial.data")
CASES = {c: [("main", c, "input.in", [])] for c in SMALL}
CASES["shaken_bed_500"] = (
    [("settle", "shaken_bed_500_settle", "settle.in", []),
     ("seed0", "shaken_bed_500", "input.in", [("datafile", BED_DATA)])]
    + [(f"perturb{k}", "shaken_bed_500", "input.in",
        [("datafile", BED_DATA), ("perturb", "1e-9"), ("seed", str(k))]) for k in (1, 2, 3, 4)]
    + [("roundoff", "shaken_bed_500", "input.in",
        [("datafile", BED_DATA), ("perturb", "1e-15"), ("seed", "11"), ("nsteps", "2000")])])
CASES["energy_shaken_bed"] = [("main", "energy_shaken_bed", "input.in",
                               [("datafile", BED_DATA)])]


def expand(path: Path, base: Path) -> str:
    """Template text with every `include FILE` (FILE relative to base) inlined."""
    out = []
    for line in path.read_text().splitlines():
        m = re.match(r"^\s*include\s+(\S+)", line)
        if m:
            inc = base / m.group(1)
            out.append(f"# ---- begin {m.group(1)} (inlined from workflow/lammps/{m.group(1)})")
            out.append(expand(inc, base).rstrip("\n"))
            out.append(f"# ---- end {m.group(1)}")
        else:
            out.append(line)
    return "\n".join(out) + "\n"


def index_vars(text: str) -> dict:
    """`variable NAME index VALUE` definitions of an input (first definition wins)."""
    vars_ = {}
    for line in text.splitlines():
        m = re.match(r"^\s*variable\s+(\S+)\s+index\s+(\S+)", line)
        if m and m.group(1) not in vars_:
            vars_[m.group(1)] = m.group(2)
    return vars_


def run_case(case: str, lmp: str) -> None:
    refdir = REFERENCE / case
    refdir.mkdir(parents=True, exist_ok=True)
    commands, versions, runs = [], set(), {}
    for run, template, inname, extra in CASES[case]:
        text = expand(TEMPLATES / f"{template}.in", TEMPLATES)
        (refdir / inname).write_text(
            f"# expanded from workflow/lammps/{template}.in by workflow/scripts/lammps_run.py\n" + text)
        rawdir = RAW / case / run
        if rawdir.exists():
            shutil.rmtree(rawdir)
        rawdir.mkdir(parents=True)
        cmd = [lmp, "-in", str(refdir / inname), "-var", "out", str(rawdir)]
        for k, v in extra:
            cmd += ["-var", k, v]
        cmd += ["-log", str(rawdir / "log.lammps"), "-screen", "none"]
        line = "OMPI_MCA_btl=self " + " ".join(shlex.quote(c) for c in cmd)
        commands.append(f"# run '{run}' (from the repository root)\n{line}")
        print(f"[{case}/{run}] {line}", flush=True)
        env = dict(os.environ, OMPI_MCA_btl="self")
        res = subprocess.run(cmd, env=env)
        log = (rawdir / "log.lammps").read_text()
        if res.returncode != 0 or "ERROR" in log:
            sys.exit(f"LAMMPS failed for {case}/{run}:\n" + log[-2000:])
        versions.add(log.splitlines()[0].strip())
        params = index_vars(text)
        params.update(dict(extra))
        runs[run] = {"dir": rawdir, "params": params, "log": log, "input": inname}
        if run == "settle":  # the shake runs read the settled state from the reference folder
            shutil.copy(rawdir / "initial.data", REFERENCE / "shaken_bed_500" / "initial.data")
    (refdir / "command.txt").write_text("\n".join(commands) + "\n")
    (refdir / "lmp_version.txt").write_text("\n".join(sorted(versions)) + "\n")
    lammps_reduce.reduce_case(case, runs, refdir)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES) + ["all"])
    ap.add_argument("--lmp", default="lmp")
    args = ap.parse_args()
    for case in (sorted(CASES, key=list(CASES).index) if args.case == "all" else [args.case]):
        run_case(case, args.lmp)


if __name__ == "__main__":
    main()
