"""The config schema accepts the three scales and rejects what it should."""
import copy

import jsonschema
import pytest
import yaml

from conftest import REPO

SCHEMA = yaml.safe_load((REPO / "workflow/schemas/config.schema.yaml").read_text())


def load(scale):
    return yaml.safe_load((REPO / f"workflow/config/{scale}.yaml").read_text())


def errors(cfg):
    return list(jsonschema.Draft7Validator(SCHEMA).iter_errors(cfg))


@pytest.mark.parametrize("scale", ["smoke", "quick", "paper"])
def test_scales_are_valid(scale):
    assert errors(load(scale)) == []


def test_scale_name_matches_file():
    for scale in ["smoke", "quick", "paper"]:
        assert load(scale)["scale"] == scale


def mutate(fn):
    cfg = copy.deepcopy(load("smoke"))
    fn(cfg)
    return errors(cfg)


def test_negative_dem_amplitude_rejected():
    assert mutate(lambda c: c["dem"]["studies"]["fig1_K_map"].update(amplitudes_m=[-6e-6, 26e-6]))


def test_negative_twoblock_amplitude_rejected():
    assert mutate(lambda c: c["twoblock"]["fig7"]["override"]["drive"].update(A=[-0.1]))
    assert mutate(lambda c: c["twoblock"]["fig7"]["override"]["drive"].update(
        A={"min": -0.1, "max": 1, "n": 3}))


def test_zero_frequency_rejected():
    assert mutate(lambda c: c["dem"]["studies"]["fig6_wall_power"].update(frequencies_Hz=[0, 100]))


def test_unknown_keys_rejected():
    assert mutate(lambda c: c.update(scael="smoke"))                        # top level
    assert mutate(lambda c: c["twoblock"].update(fig10={"base": "x", "mu_min": False}))
    assert mutate(lambda c: c["twoblock"]["fig7"]["override"].update(sweeps={}))
    assert mutate(lambda c: c["dem"]["studies"]["fig4_eta_pressure"].update(presure_Pa=[92]))


def test_a_scale_of_ones_own_needs_a_safe_name():
    # A study of one's own names its own results/<scale>/ (workflow/config/examples/); the name
    # becomes part of paths and commands, so it is letters, digits, _ and - only.
    for ok in ("mystudy", "huge", "study-2_b"):
        assert not mutate(lambda c: c.update(scale=ok)), ok
    for bad in ("my study", "../x", "a;b", "", "-x", "a/b"):
        assert mutate(lambda c: c.update(scale=bad)), bad


def test_sweep_needs_exactly_one_variable():
    assert mutate(lambda c: c["twoblock"]["fig7"]["override"].update(
        sweep={"f": 0.1, "Gamma": 1.0}))


def test_dem_variant_must_be_known():
    assert mutate(lambda c: c["dem"]["studies"]["fig1_K_map"].update(variant="novan"))


def test_dem_enabled_at_every_scale():
    # The DEM figures are part of every scale's `all` (CI runs the smoke scale's).
    for scale in ["smoke", "quick", "paper"]:
        assert load(scale)["dem"]["enabled"] is True


def test_paper_grids_are_the_spec_grids():
    dem = load("paper")["dem"]
    st = dem["studies"]
    grid = [20, 30, 50, 70, 100, 150, 200, 300, 400, 500, 700, 1000]
    for name in ("fig1_K_map", "fig3_eta_gamma", "fig3_K_gamma", "fig4_eta_pressure",
                 "fig6_wall_power"):
        assert st[name]["frequencies_Hz"] == grid, name
        assert st[name]["seeds"] == 3, name

    def um(xs):
        return [round(x * 1e6, 6) for x in xs]

    assert um(st["fig1_K_map"]["amplitudes_m"]) == [6, 10, 14, 20, 26, 40, 58]
    assert um(st["fig3_eta_gamma"]["amplitudes_m"]) == [14, 26, 58]
    assert um(st["fig4_eta_pressure"]["amplitudes_m"]) == [6, 14, 26, 58]
    assert st["fig4_eta_pressure"]["pressures_Pa"] == [31, 92, 308, 924]
    assert st["fig5_K_pressure"]["frequencies_Hz"] == [400]
    assert st["fig5_K_pressure"]["pressures_Pa"] == [31, 92, 308, 924]
    assert um(st["fig6_wall_power"]["amplitudes_m"]) == [26]
    assert st["fig6_wall_power"]["variant"] == "wallpower"
    assert st["fig1_K_map"]["variant"] == "novane" and st["fig4_eta_pressure"]["variant"] == "vane"
    assert dem["time"]["transient"] == 13.0 and dem["time"]["measure"] == 33.0
