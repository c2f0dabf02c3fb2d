#!/usr/bin/env python3
"""Run one LAMMPS cross-check case and rewrite reference/lammps/<case>/.

usage: lammps_run.py CASE [--lmp lmp]      (run from the repository root)

For every LAMMPS run of the case the template workflow/lammps/<template>.in is
expanded (its `include parts/...` lines inlined) into reference/lammps/<case>/,
lmp is run on that expanded file from the repository root with the raw output
going to build/lammps_raw/<case>/<run>/, and the case-family reducer
(lib/lammps/; lammps_reduce.py redoes only this step) turns the raw output into the small
CSV/YAML files.
"""
import argparse
import os
import shlex
import shutil
import subprocess
import sys

from lib.lammps import reduce_case
from lib.lammps.cases import CASES, RAW, REFERENCE, TEMPLATES, expand, run_record


def run_case(case: str, lmp: str) -> None:
    refdir = REFERENCE / case
    refdir.mkdir(parents=True, exist_ok=True)
    commands, versions, runs = [], set(), {}
    for run, template, inname, extra in CASES[case]:
        text = expand(TEMPLATES / f"{template}.in", TEMPLATES)
        (refdir / inname).write_text(f"# expanded from workflow/lammps/{template}.in by "
                                     "workflow/scripts/lammps_run.py\n" + text)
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
        runs[run] = run_record(text, extra, rawdir, inname)
        if run == "settle":  # the shake runs read the settled state from the reference folder
            shutil.copy(rawdir / "initial.data", REFERENCE / "shaken_bed_500" / "initial.data")
    (refdir / "command.txt").write_text("\n".join(commands) + "\n")
    (refdir / "lmp_version.txt").write_text("\n".join(sorted(versions)) + "\n")
    reduce_case(case, runs, refdir)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("case", choices=sorted(CASES) + ["all"])
    ap.add_argument("--lmp", default="lmp")
    args = ap.parse_args()
    for case in (sorted(CASES, key=list(CASES).index) if args.case == "all" else [args.case]):
        run_case(case, args.lmp)


if __name__ == "__main__":
    main()
