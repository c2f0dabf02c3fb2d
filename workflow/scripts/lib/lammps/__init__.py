"""The LAMMPS cross-check cases (reference/lammps/; rules/lammps.smk): cases.py says which LAMMPS
runs each case is, lammps_run.py runs them, and the case-family reducers turn their raw output
into the committed CSV/YAML files: two_grains.py (head_on_*, oblique_*), wall.py (wall_*),
shaken_bed.py, energy.py, with readme.py (the case's README.md) and vibro_config.py (the vibro
config that replays the case). lammps_reduce.py reduces a case again from its raw output."""
from .energy import reduce_energy
from .readme import write_case_readme
from .shaken_bed import reduce_shaken_bed
from .two_grains import reduce_two_grains
from .vibro_config import vibro_config
from .wall import reduce_wall


def reduce_case(case, runs, refdir):
    """Every reference file of a case from its runs' records (cases.run_record)."""
    if case.startswith("head_on") or case.startswith("oblique"):
        s, fr = reduce_two_grains(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, fr, runs["main"]["params"], refdir)
    elif case.startswith("wall_"):
        s, fr = reduce_wall(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, fr, runs["main"]["params"], refdir)
    elif case == "shaken_bed_500":
        s = reduce_shaken_bed(case, runs, refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, None, runs["seed0"]["params"], refdir)
    elif case == "energy_shaken_bed":
        s = reduce_energy(case, runs["main"], refdir)
        write_case_readme(case, runs, refdir, s)
        vibro_config(case, s, None, runs["main"]["params"], refdir)
    else:
        raise ValueError(case)
