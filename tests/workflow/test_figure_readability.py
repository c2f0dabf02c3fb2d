"""Readability of the figures (issue 25, item 8): tick labels that never overlap on log axes of
any span (figlib.log_ticks; Figure 1(b) and the speed figure at the smoke scale's grids), value
labels of the speed figure that do not overprint each other (figlib.declutter), Figure 3 without
an empty panel and with the seed's panel letters, Figure 2's blade seen face-on whatever angle
the vane ended at, and micrometres written "µm" in every figure script.

The figure scripts run in this process on small tables, with figlib.finish replaced by a
function that keeps the drawn figure, so the test reads the laid-out artists themselves."""
import re
import sys

import h5py
import matplotlib
import numpy as np
import pandas as pd
import pytest

from conftest import REPO, SCRIPTS
from lib import figlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture
def capture(monkeypatch):
    """run(script, argv) -> the figure the script finished, drawn (layout final)."""
    kept = []

    def finish(fig, args, inputs, extra=None):
        fig.canvas.draw()
        kept.append(fig)

    monkeypatch.setattr(figlib, "finish", finish)

    def run(script, argv):
        mod = __import__(script)
        monkeypatch.setattr(sys, "argv", [script + ".py"] + [str(a) for a in argv])
        mod.main()
        assert kept, f"{script} finished no figure"
        return kept.pop()

    yield run
    plt.close("all")


def tick_label_boxes(ax, axis="x"):
    """Window extents of the tick labels drawn on an axis (inside the view, with text)."""
    a = ax.xaxis if axis == "x" else ax.yaxis
    lo, hi = sorted(a.get_view_interval())
    r = ax.figure.canvas.get_renderer()
    out = []
    for tick in a.get_major_ticks() + a.get_minor_ticks():
        lab = tick.label1
        if (lab.get_visible() and lab.get_text().strip() and tick.get_visible()
                and lo * (1 - 1e-9) <= tick.get_loc() <= hi * (1 + 1e-9)):
            out.append((lab.get_text(), lab.get_window_extent(r)))
    return out


def assert_apart(boxes, what):
    for i, (ta, a) in enumerate(boxes):
        for tb, b in boxes[i + 1:]:
            assert not a.overlaps(b), f"{what}: '{ta}' and '{tb}' overlap"


@pytest.mark.parametrize("lo,hi", [(50, 400), (31, 92), (0.46, 0.47), (30, 1000), (0.2, 0.95),
                                   (1e-10, 1e-7), (830, 9700), (2.0e-9, 1.9e-7), (9.5, 52.0)])
def test_log_ticks_label_every_span_without_overlap(lo, hi):
    figlib.use_style()
    fig, ax = plt.subplots(figsize=(3.0, 2.5))
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlim(lo, hi)
    ax.set_ylim(lo, hi)
    figlib.log_ticks(ax, "x")
    figlib.log_ticks(ax, "y")
    fig.canvas.draw()
    for axis in "xy":
        boxes = tick_label_boxes(ax, axis)
        assert len(boxes) >= 2, (axis, lo, hi, [t for t, _ in boxes])
        assert_apart(boxes, f"{axis} axis over [{lo}, {hi}]")
    plt.close(fig)


def test_log_ticks_use_the_grid_when_it_fits():
    fig, ax = plt.subplots(figsize=(4.0, 3.0))
    ax.set_xscale("log")
    ax.set_xlim(45, 440)
    figlib.log_ticks(ax, "x", values=[50, 150, 400])
    fig.canvas.draw()
    assert [t for t, _ in tick_label_boxes(ax)] == ["50", "150", "400"]
    plt.close(fig)


def k_table(path, freqs, amps=(14.0, 58.0), pressures=(92.0,)):
    rows = []
    for p in pressures:
        for a in amps:
            for f in freqs:
                gamma = (2 * np.pi * f) ** 2 * a * 1e-6 / 9.81
                k = 1e-8 * a / 14 * np.sqrt(f / 50) * (p / 92) ** 0.2
                rows.append(dict(A_um=a, A_m=a * 1e-6, f_Hz=f, p_Pa=p, Gamma=gamma, K=k,
                                 K_err=0.05 * k, Kp=p * np.pi * 0.002 ** 3))
    pd.DataFrame(rows).to_csv(path, index=False)


@pytest.mark.parametrize("freqs", [(50.0, 150.0, 400.0), (30, 50, 100, 200, 400, 700, 1000),
                                   (100.0, 150.0, 200.0)])
def test_fig1_b_ticks_apart_at_smoke_and_quick_grids(tmp_path, capture, freqs):
    k_table(tmp_path / "K.csv", freqs)
    fig = capture("fig1_K_map", ["--table", tmp_path / "K.csv", "--out", tmp_path / "f1",
                                 "--scale", "test"])
    ax_b = [ax for ax in fig.axes if ax.get_title().startswith("(b)")][0]
    for axis in "xy":
        boxes = tick_label_boxes(ax_b, axis)
        assert len(boxes) >= 2, [t for t, _ in boxes]
        assert_apart(boxes, f"Figure 1(b) {axis}, f = {freqs}")
    if len(freqs) == 3:  # a grid of less than a decade is labelled by its own frequencies
        assert [t for t, _ in tick_label_boxes(ax_b)] == [f"{f:g}" for f in freqs]


def test_fig5_ticks_are_the_pressures(tmp_path, capture):
    k_table(tmp_path / "K.csv", (400.0,), pressures=(31.0, 92.0))
    fig = capture("fig5_K_pressure", ["--table", tmp_path / "K.csv", "--out", tmp_path / "f5",
                                      "--scale", "test"])
    assert [t for t, _ in tick_label_boxes(fig.axes[0])] == ["31", "92"]


def speed_table(path, rheo_costs, skin_costs):
    """A speed_vs_error.csv as speed_table.py writes it: rheometer dt, skin, lid and mode runs
    (costs in s) and two-grain impacts (cost in steps); the reference rows have error 0."""
    rows = []

    def add(study, knob, value, cost, errs, steps=""):
        for q, e in errs.items():
            rows.append(dict(study=study, knob=knob, value=value, quantity=q, result=1.0,
                             reference=1.0, error=e, error_err=0.5 * e, cost_s=cost,
                             loop_wall_time_s=cost, cost_per_step_ms=0.15, steps=steps))
    for (dt, cost), e in zip(rheo_costs, (0.0, 2e-3, 1e-2, 9e-2)):
        add("rheometer", "dt", dt, cost, {"K": e, "Omega": 2 * e, "lid_z": e / 50})
    for skin, cost in skin_costs:
        add("rheometer", "skin", skin, cost, {"K": 0.0, "Omega": 0.0, "lid_z": 0.0})
    add("rheometer", "lid", "spheres", skin_costs[1][1], {"K": 0.0, "Omega": 0.0, "lid_z": 0.0})
    ref = skin_costs[1][1]
    add("rheometer", "lid", "plate", ref * 0.9, {"K": 0.03, "Omega": 0.1, "lid_z": 0.002})
    add("rheometer", "mode", "fast", ref * 0.4, {"K": 0.04, "Omega": 0.03, "lid_z": 0.002})
    for speed, base in (("0.1 m/s", 5404), ("1 m/s", 1080)):
        for dt, div, e in ((5e-6, 1, 0.0), (1e-5, 2, 1.6e-3), (2e-5, 4, 2.6e-3),
                           (2.5e-5, 5, 5e-4)):
            add(f"impact {speed}", "dt", dt, 0.03, {"restitution": e, "peak_stored_energy": e},
                steps=base // div)
    pd.DataFrame(rows).to_csv(path, index=False)


@pytest.mark.parametrize("rheo,skins", [
    # the smoke scale's costs (20 Dec): the three skins within 1 % of each other
    ([(5e-6, 0.908), (1e-5, 0.462), (2e-5, 0.261), (2.5e-5, 0.218)],
     [(5e-4, 0.4665), (1e-3, 0.4621), (2e-3, 0.4672)]),
    # the quick scale's (committed table)
    ([(5e-6, 42.7), (1e-5, 23.2), (2e-5, 15.1), (2.5e-5, 9.4)],
     [(5e-4, 23.4), (1e-3, 23.2), (2e-3, 27.9)])])
def test_speed_figure_labels_apart(tmp_path, capture, rheo, skins):
    speed_table(tmp_path / "speed.csv", rheo, skins)
    fig = capture("speed_vs_error_figure", ["--table", tmp_path / "speed.csv", "--out",
                                            tmp_path / "sp", "--scale", "test"])
    r = fig.canvas.get_renderer()
    for ax in fig.axes:
        boxes = tick_label_boxes(ax, "x")
        assert len(boxes) >= 2, (ax.get_title(), [t for t, _ in boxes])
        assert_apart(boxes, f"{ax.get_title()} x ticks")
        notes = [(t.get_text(), t.get_window_extent(r)) for t in ax.texts
                 if isinstance(t, matplotlib.text.Annotation)]
        assert_apart(notes, f"{ax.get_title()} value labels")
        frame = ax.get_window_extent(r)
        for text, box in notes:
            assert frame.y0 <= box.y0 and box.y1 <= frame.y1, (ax.get_title(), text)


def fig3_tables(tmp_path):
    for variant in ("vane", "novane"):
        rows = []
        for a in (14.0, 58.0):
            for f in (50.0, 150.0, 400.0):
                gamma = (2 * np.pi * f) ** 2 * a * 1e-6 / 9.81
                r = dict(study="t", variant=variant, A_um=a, A_m=a * 1e-6, f_Hz=f, p_Pa=92.0,
                         Gamma=gamma, Kp=2.3e-6, n_seeds=1)
                for col, val in (("K", 1e-8 * gamma), ("eta", 1e-4 / gamma),
                                 ("Kbar", 0.01 * gamma), ("omega_deg_s", 60.0 * gamma)):
                    r.update({col: val, col + "_err": 0.05 * val, col + "_seed_min": val,
                              col + "_seed_max": val})
                rows.append(r)
        pd.DataFrame(rows).to_csv(tmp_path / f"{variant}.csv", index=False)


def test_fig3_without_experiment_has_no_empty_panel(tmp_path, capture):
    fig3_tables(tmp_path)
    fig = capture("fig3_eta_gamma", ["--eta", tmp_path / "vane.csv", "--K",
                                     tmp_path / "novane.csv", "--experiment",
                                     tmp_path / "absent.csv", "--out", tmp_path / "f3",
                                     "--scale", "test"])
    titles = [ax.get_title()[:3] for ax in fig.axes]
    # three panels, every one with data, lettered as the seed's (and the report's, the claims')
    assert titles == ["(b)", "(c)", "(d)"]
    assert all(ax.lines or ax.collections for ax in fig.axes)
    note = " ".join(t.get_text() for t in fig.texts)
    assert "(a)" in note and "absent.csv" in note and "Gamma, eta" in note


def test_fig3_with_experiment_has_four_panels(tmp_path, capture):
    fig3_tables(tmp_path)
    pd.DataFrame(dict(Gamma=[0.5, 1, 2], eta=[4e-4, 2e-4, 1e-4])).to_csv(tmp_path / "e.csv",
                                                                         index=False)
    fig = capture("fig3_eta_gamma", ["--eta", tmp_path / "vane.csv", "--K",
                                     tmp_path / "novane.csv", "--experiment", tmp_path / "e.csv",
                                     "--out", tmp_path / "f3", "--scale", "test"])
    assert [ax.get_title()[:3] for ax in fig.axes] == ["(a)", "(b)", "(c)", "(d)"]


def snapshot_run(path, angle_deg):
    """A run file with one snapshot: a 10 x 4 blade at 20 mm, turned by angle_deg about z,
    a few hundred grains around it and a square lid, as /particles/snapshots holds them."""
    rng = np.random.default_rng(3)
    u = np.arange(10) * 0.003 - 0.0135
    h = np.arange(4) * 0.003 + 0.0155
    bu, bz = np.meshgrid(u, h)
    a = np.radians(angle_deg)
    vane = np.column_stack([bu.ravel() * np.cos(a), bu.ravel() * np.sin(a), bz.ravel()])
    r = 0.04 * np.sqrt(rng.random(400))
    t = rng.random(400) * 2 * np.pi
    grains = np.column_stack([r * np.cos(t), r * np.sin(t), 0.002 + 0.028 * rng.random(400)])
    lx, ly = np.meshgrid(np.linspace(-0.04, 0.04, 20), np.linspace(-0.04, 0.04, 20))
    lid = np.column_stack([lx.ravel(), ly.ravel(), np.full(lx.size, 0.034)])
    x = np.vstack([grains, vane, lid])
    body = np.concatenate([np.full(len(grains), -1), np.zeros(len(vane)), np.ones(len(lid))])
    with h5py.File(path, "w") as f:
        p = f.create_group("parameters").attrs
        for k, v in {"scene.kind": "rheometer", "scene.container.disk_radius": 0.01,
                     "scene.container.radius": 0.045, "scene.container.cone_height": 0.015,
                     "scene.amplitude": 58e-6, "scene.frequency": 150.0,
                     "scene.pressure": 92.0}.items():
            p[k] = v
        s = f.create_group("particles/snapshots")
        s["position/value"] = x[None]
        s["position/time"] = np.array([0.07])
        s["velocity/value"] = 0.01 * rng.standard_normal((1,) + x.shape)
        s["body"] = body.astype(np.int32)
        s["body"].attrs["names"] = [b"vane", b"lid"]
        f["observables/snapshots/lid_z/value"] = np.array([0.033])


@pytest.mark.parametrize("angle", [0.0, 37.0, 90.0, -62.0, 179.0])
def test_fig2_shows_the_blade_face_on(tmp_path, capture, angle):
    snapshot_run(tmp_path / "run.h5", angle)
    fig = capture("fig2_apparatus", ["--run", tmp_path / "run.h5", "--out", tmp_path / "f2",
                                     "--scale", "test"])
    ax = fig.axes[0]
    vane = [c for c in ax.collections if c.get_label().startswith("vane")][0]
    grains = [c for c in ax.collections if c.get_array() is not None][0]
    # On screen the blade is 30 mm wide by 10 mm high (face-on), not a strip 10 mm high and a
    # sphere wide (edge-on); and it is drawn over the grains behind it.
    px = ax.transData.transform(vane.get_offsets())
    width, height = np.ptp(px[:, 0]), np.ptp(px[:, 1])
    assert width > 2.0 * height, (angle, width, height)
    assert vane.get_zorder() > grains.get_zorder() and not ax.computed_zorder
    assert "\u00b5m" in fig._suptitle.get_text() and " um" not in fig._suptitle.get_text()


def test_micrometres_are_written_as_such_in_every_figure_script():
    """No "um" and no math-italic $\\mu$m in the figures' text: figlib.UM (µm) everywhere."""
    bad = re.compile(r"""\$\\mu\$\s*m|[0-9}]\s*um\b|\[um\]|"um\b""")
    scripts = [p for p in SCRIPTS.glob("*.py") if "figlib" in p.read_text()]
    scripts += [SCRIPTS / "lib" / "movie.py"]
    assert len(scripts) >= 12
    found = [f"{p.relative_to(REPO)}:{i}: {line.strip()}" for p in scripts
             for i, line in enumerate(p.read_text().splitlines(), 1)
             if bad.search(line) and "--amplitude-um" not in line]
    assert not found, "\n".join(found)
