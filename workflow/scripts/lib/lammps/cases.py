"""The LAMMPS cross-check cases (reference/lammps/<case>/): which LAMMPS runs each case is,
from which template of workflow/lammps/, and how a run's input and parameters are read."""
import re
from pathlib import Path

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


def run_record(text, extra, rawdir, inname):
    """What the reducers read of one LAMMPS run: its raw folder, its parameters (the input's
    index variables with the command line's -var values over them), its log and input name."""
    params = index_vars(text)
    params.update(dict(extra))
    return {"dir": rawdir, "params": params, "log": (rawdir / "log.lammps").read_text(),
            "input": inname}


def raw_runs(case, raw=RAW, templates=TEMPLATES):
    """The records of a case's runs from their raw output of an earlier lammps_run.py."""
    return {run: run_record(expand(templates / f"{template}.in", templates), extra,
                            raw / case / run, inname)
            for run, template, inname, extra in CASES[case]}
