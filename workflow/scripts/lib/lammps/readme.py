"""The README.md of a LAMMPS reference case (reference/lammps/<case>/README.md)."""
from pathlib import Path

from .io import CSV_COLS


NOTES = {
    "plane": "LAMMPS uses rwall = 0 for zplane, i.e. R* = r in the Hertz factor sqrt(delta R*).",
    "cylinder": "LAMMPS uses rwall = -2R for a grain inside zcylinder (R* = r rw/(rw + r) = "
                "2Rr/(2R - r) = 2.222 mm for R = 10 mm), not the geometric -R (R* = 2.5 mm); the "
                "curvature_check in summary.yaml infers R* from the dumped force and confirms -2R. "
                "wiggle on a zcylinder changes only the wall velocity (along z), not its geometry.",
    "cone": "LAMMPS region cone gives rwall = -2 * (cone radius at the contact point), i.e. not "
            "the geometric normal curvature -r_local/cos(alpha); curvature_check confirms it. With "
            "'open' faces the region's match() is always true and surface() also tries the "
            "exterior side (a grain below/outside the cone would be pushed from outside).",
}


def write_case_readme(case, runs, refdir, summary):
    first = runs[list(runs)[-1] if case != "shaken_bed_500" else "seed0"]
    tmpl = Path("workflow/lammps") / f"{case}.in"
    head = []
    for ln in tmpl.read_text().splitlines():
        if not ln.startswith("#"):
            break
        head.append(ln.lstrip("#").strip())
    desc = " ".join(head).rstrip(".")
    p = first["params"]
    parts = [f"# LAMMPS reference: {case}", "", desc + ".",
             f"dt = {p['dt']} s, neighbour skin = {p['skin']} m (neigh_modify delay 0 every 1 "
             "check yes), newton off, one process, LAMMPS version in lmp_version.txt, the exact "
             "input(s) in input.in" + (" and settle.in" if case == "shaken_bed_500" else "") +
             ", the command line(s) in command.txt."]
    if "contact" in summary:
        c = summary["contact"]
        parts.append(f"Contact from step {c['first_step']} to {c['last_step']} "
                     f"(duration {c['duration_s']:.7g} s, 1-step resolution); normal restitution "
                     f"{summary['restitution_normal']:.6g} (definition in summary.yaml).")
        parts.append("trajectory.csv has one row per grain per dumped step (every "
                     f"{p['dump_every']} steps, step 0 included; forces and torques of that step, "
                     "end-of-step velocities), columns " + CSV_COLS + ". The step-0 row is the "
                     "exact initial state (LAMMPS parsed the decimal input); vibro_configs/"
                     + case + ".yaml repeats it.")
    for k, note in NOTES.items():
        if k in case:
            parts.append(note)
    if case.startswith("wall_"):
        cc = summary["curvature_check"]
        parts.append(f"Curvature check: inferred R* = {cc['R_star_inferred_median_m']:.10g} m, "
                     f"LAMMPS formula {cc['R_star_lammps_formula_m']:.10g} m, true geometry "
                     f"{cc['R_star_true_geometry_m']:.10g} m.")
    if case == "shaken_bed_500":
        parts.append("Files: initial.data (write_data of the settled bed), initial_state.csv "
                     "(the same, columns id,x,y,z,vx,vy,vz,wx,wy,wz,radius,density), "
                     "trajectory_all.csv (all grains at steps 0..10 and every 200 steps to 2000), "
                     "trajectory_tracked.csv (ids 1, 26, ..., 476 every 10 steps to 2000), "
                     "statistics.csv (every 100 steps: per-grain translational and rotational KE, "
                     "grain-grain, floor and side contacts, centre-of-mass height, for the "
                     "reference run and 4 runs with velocities perturbed by 1e-9 m/s), "
                     "divergence.csv (distance of the perturbed runs and of a 1e-15 m/s "
                     "'round-off' run from the reference trajectory), summary.yaml (spread of the "
                     "window means across runs). A vibro trajectory that differs from LAMMPS only "
                     "by round-off should stay about as close as the 'roundoff' run.")
    if case == "energy_shaken_bed":
        parts.append("energy.csv (every 10 steps): W_walls (work of both walls), KE_trans, KE_rot, "
                     "PE_grav, elastic normal energy of wall and pair contacts, dissipation = "
                     "W_walls - delta(KE + PE + E_el); definitions in summary.yaml.")
    parts.append(f"Regenerate: `snakemake -s workflow/Snakefile -c1 crosscheck` (all cases) or "
                 f"`/usr/bin/python3 workflow/scripts/lammps_run.py {case}` from the repository "
                 "root; raw output goes to build/lammps_raw/" + case + "/.")
    (refdir / "README.md").write_text(parts[0] + "\n\n" + " ".join(parts[2:]) + "\n")
