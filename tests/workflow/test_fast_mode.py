"""The workflow's fast mode (config dem.lid = plate with dem.time.dt = 2.5e-5 s): the lidded
studies run under the plate from packings settled under it, the lid-less wall-power runs keep
no lid (and the glued lid's packing, the only one vibro takes for a lid-less run), and the speed
study keeps its glued-lid reference."""
import re
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO, SNAKEMAKE
from lib.points import packing_kind, packings


def test_packing_kinds_follow_the_lid():
    assert [packing_kind(v) for v in ("vane", "novane", "wallpower", "plate")] == [
        "vane", "novane", "novane", "plate"]
    assert [packing_kind(v, "plate") for v in ("vane", "novane", "wallpower", "plate")] == [
        "plate", "novaneplate", "novane", "plate"]


def test_no_glued_lid_packing_for_the_studies_in_the_fast_mode():
    dem = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())["dem"]
    default_kinds = {k for k, _, _ in packings(dem)}
    fast_kinds = {k for k, _, _ in packings(dict(dem, lid="plate"))}
    assert default_kinds == {"vane", "novane"}
    # The wall-power study has no lid: its packing settles under the glued lid in both modes.
    assert fast_kinds == {"plate", "novaneplate", "novane"}


@pytest.mark.parametrize("lid, expected", [
    ("spheres", {"vane": "spheres", "novane": "spheres", "wallpower": "none", "plate": "plate"}),
    ("plate", {"vane": "plate", "novane": "plate", "wallpower": "none", "plate": "plate"})])
def test_run_config_puts_the_plate_where_there_is_a_lid(lid, expected):
    # The fast mode's plate replaces the glued lid of the vane and no-vane runs; the lid-less
    # wall-power runs stay without one.
    from lib import jobconfig
    base = yaml.safe_load((REPO / "workflow/config/dem/rheometer.yaml").read_text())
    for variant, model in expected.items():
        text = jobconfig.run_config(base, variant, "58", 100.0, 92.0, 1, None, 0.01, 0.02,
                                    lid=lid)
        assert yaml.safe_load(text)["scene"]["lid"] == {"model": model}, (lid, variant)


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
def test_fast_mode_run_configs(tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    cfg["results"] = str(tmp_path / "results")  # empty: every job is planned
    cfg["dem"]["lid"] = "plate"
    cfg["dem"]["time"]["dt"] = 2.5e-5
    f = tmp_path / "fast.yaml"
    f.write_text(yaml.safe_dump(cfg))
    out = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "-n", "-p", "--nolock",
                          "--configfile", str(f)], cwd=REPO, capture_output=True, text=True,
                         timeout=180)
    text = out.stdout + out.stderr
    assert out.returncode == 0, text
    run_cmds = [line for line in text.splitlines()
                if "dem_config.py run" in line and "/dem/runs/" in line]
    assert run_cmds, text
    for line in run_cmds:
        variant = re.search(r"--variant (\w+)", line).group(1)
        assert "--set time.dt=2.5e-05" in line, line
        # Every run config gets the scale's lid; make_dem_config.py puts the plate only where the
        # variant has a lid (test_run_config_puts_the_plate_where_there_is_a_lid).
        assert "--lid plate" in line, line
        kind = re.search(r"/dem/packings/(\w+)_p", line).group(1)
        want = {"vane": "plate", "novane": "novaneplate", "wallpower": "novane"}[variant]
        assert kind == want, line
    pack_cmds = [line for line in text.splitlines() if "dem_config.py pack" in line]
    made = {re.search(r"/dem/packings/(\w+)_p[0-9.]+_s\d+\.csv", line).group(1): line
            for line in pack_cmds}
    assert "--lid plate" in made["novaneplate"] and "--vane 0" in made["novaneplate"]
    assert "--lid plate" in made["plate"] and "--vane 1" in made["plate"]
    # The speed study still compares against the glued lid: its sphere-lid packing stays.
    assert "--lid spheres" in made["vane"] and "--lid spheres" in made["novane"]
