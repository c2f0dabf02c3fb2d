"""No shell from data (issue 24, item 1): every path a rule's `shell:` command interpolates is
quoted, and the path-valued config keys are held to safe characters by the schema, so a value
with ; $() ` a space or a quote is refused naming its key, before anything runs."""
import re
import shutil
import subprocess

import pytest
import yaml

from conftest import REPO, SNAKEMAKE, private_config
from lib.configcheck import unsafe_values

RULES = sorted((REPO / "workflow/rules").glob("*.smk")) + [REPO / "workflow/Snakefile"]
# Parameters that are several shell words, each quoted where it is built (words(), json_arg(),
# shlex.quote in rules/*.smk): they must not be quoted again as one word.
WORDS = {"params.overrides", "params.checkpoint", "params.runs", "params.args", "params.points",
         "params.modes", "params.packs", "params.seed_window", "params.section", "params.speed",
         "params.cost", "params.figures", "params.packings", "params.convergence",
         "params.seed_windows",
         "params.twoblock", "params.files", "params.mode", "params.override", "params.dts",
         "params.speeds", "params.reference", "params.variants", "CONV_SECTION"}

# Every path-valued key (and the names that become paths), as dotted paths into a config.
PATH_KEYS = ["results", "vibro", "lmp", "dem.base", "convergence.base", "twoblock.fig7.base",
             "twoblock.fig8_hertz.base", "twoblock.fig8_hooke.base",
             "twoblock.one_particle_energy.base", "crosscheck.tests.two_body",
             "crosscheck.tests.shaken_bed", "experiment.fig3a", "report.convergence",
             "report.seed_windows"]
NAME_KEYS = ["scale", "slurm.account", "slurm.partition"]
BAD = {"semicolon": "x;touch {mark}", "subshell": "$(touch {mark})", "backquote": "`touch {mark}`",
       "space": "my results", "quote": "it's", "dquote": 'a"b', "dash": "-rf"}


def shell_blocks(path):
    text = path.read_text()
    return [m.group(2) for m in re.finditer(r"\n(\s+)shell:\n((?:\1\s+.*\n)+)", text)]


def test_every_shell_field_is_quoted():
    unquoted = []
    for path in RULES:
        for body in shell_blocks(path):
            if body.lstrip().startswith("f\""):   # an f-string: paths through shlex.quote
                for expr in re.findall(r"(?<!\{)\{([^{}]+)\}(?!\})", body):
                    if not expr.startswith("shlex.quote(") and not expr.endswith(":q}"):
                        if not (expr.startswith("{") and expr.endswith(":q")):
                            unquoted.append(f"{path.name}: {{{expr}}}")
                continue
            for field in re.findall(r"(?<!\{)\{([^{}]+)\}(?!\})", body):
                if field.endswith(":q") or field in WORDS or field == "threads" \
                        or field.startswith("resources."):
                    continue
                unquoted.append(f"{path.name}: {{{field}}}")
    assert unquoted == []


def set_key(cfg, dotted, value):
    node = cfg
    *head, last = dotted.split(".")
    for k in head:
        node = node.setdefault(k, {})
    node[last] = value


@pytest.mark.parametrize("key", PATH_KEYS + NAME_KEYS)
@pytest.mark.parametrize("bad", sorted(BAD))
def test_unsafe_value_is_refused_naming_the_key(key, bad, tmp_path):
    cfg = yaml.safe_load((REPO / "workflow/config/smoke.yaml").read_text())
    set_key(cfg, key, BAD[bad].format(mark=tmp_path / "MARK"))
    lines = unsafe_values(cfg)
    assert any(line.startswith(f"config key {key} = ") for line in lines), lines


def test_override_and_preparation_names_are_checked():
    cfg = yaml.safe_load((REPO / "workflow/config/quick.yaml").read_text())
    cfg["dem"]["pack_overrides"]["x;rm -rf y"] = 1
    cfg["convergence"]["preparations"]["a b"] = {}
    text = "\n".join(unsafe_values(cfg))
    assert "config key dem.pack_overrides.x;rm -rf y" in text
    assert "preparation name 'a b'" in text


def test_the_shipped_configs_are_safe():
    for scale in ("smoke", "quick", "paper"):
        assert unsafe_values(yaml.safe_load((REPO / f"workflow/config/{scale}.yaml")
                                            .read_text())) == []


def test_every_string_key_of_the_schema_has_a_character_rule():
    text = (REPO / "workflow/schemas/config.schema.yaml").read_text()
    schema = yaml.safe_load(text)
    assert "{type: string}" not in text and "type: string," not in text

    def walk(node, where):
        if isinstance(node, dict):
            if node.get("type") == "string":
                assert "pattern" in node, where
            for k, v in node.items():
                walk(v, f"{where}.{k}")
        elif isinstance(node, list):
            for i, v in enumerate(node):
                walk(v, f"{where}[{i}]")
    walk(schema, "schema")


@pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")
@pytest.mark.parametrize("key", PATH_KEYS + ["scale"])
def test_dry_run_refuses_shell_characters_and_runs_nothing(key, tmp_path):
    mark = tmp_path / "MARK"
    value = f"x;touch {mark}1 $(touch {mark}2) `touch {mark}3` 'q\" y"
    cfg = yaml.safe_load(private_config(tmp_path).read_text())
    set_key(cfg, key, value)
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(cfg))
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", "all", "deposit", "-n", "-p",
                        "--nolock", "--configfile", str(f)], cwd=REPO, capture_output=True,
                       text=True, timeout=120)
    out = r.stdout + r.stderr
    assert r.returncode != 0
    assert f"config key {key} = " in out and "is refused" in out, out[-2000:]
    assert list(tmp_path.glob("MARK*")) == []
    assert not (tmp_path / "results").exists()
