"""reference/parameters.yaml: checked on load, and README's table is generated from it."""
import pytest

from lib import parameters
from conftest import REPO


def test_every_row_is_complete_and_marked():
    rows = parameters.load(REPO / "reference/parameters.yaml")
    assert rows and all(r["source"] in ("seed", "assumed") for r in rows)
    by = {r["key"]: r for r in rows}
    assert by["scene.container.radius"]["source"] == "seed"       # docs/rheometer.md: (seed)
    assert by["scene.container.height"]["source"] == "assumed"    # docs/rheometer.md: (assumed)
    assert by["scene.blade.center_z"]["source"] == "assumed"
    assert by["scene.torque"]["value"] == 0.006


def test_readme_table_matches_the_data_file():
    table = parameters.markdown(parameters.load(REPO / "reference/parameters.yaml"))
    readme = (REPO / "README.md").read_text()
    assert parameters.readme_block(readme) == table, (
        "README's parameter table differs from reference/parameters.yaml: run "
        "/usr/bin/python3 workflow/scripts/parameters.py --update-readme README.md")


def test_markdown_numbers():
    assert parameters.plain_number(6.1e7) == "6.1e7"
    assert parameters.plain_number(1e-5) == "1e-5"
    assert parameters.plain_number(0.002) == "0.002"
    assert parameters.plain_number(2600) == "2600"
    assert parameters.plain_number(2.3e5) == "2.3e5" and parameters.plain_number(2e-4) == "2e-4"
    assert parameters.plain_number(-1.5e-7) == "-1.5e-7" and parameters.plain_number(0.0) == "0"


@pytest.mark.parametrize("row, message", [
    ("{group: g, key: k, value: 1, unit: m, meaning: x, source: guessed}", "source is 'guessed'"),
    ("{group: g, key: k, value: 1, unit: m, meaning: x}", "missing source"),
    ("{group: g, key: k, value: on, unit: m, meaning: x, source: seed}", "not a number"),
    ("{group: g, key: k, value: 1, unit: m, meaning: x, source: seed, note: y}", "unknown field"),
])
def test_bad_rows_are_refused_naming_the_row(tmp_path, row, message):
    f = tmp_path / "p.yaml"
    f.write_text(f"parameters:\n  - {row}\n")
    with pytest.raises(parameters.ParameterError, match=message) as e:
        parameters.load(f)
    assert "p.yaml: parameters[0]" in str(e.value)


def test_duplicate_key_is_refused(tmp_path):
    f = tmp_path / "p.yaml"
    row = "{group: g, key: k, value: 1, unit: m, meaning: x, source: seed}"
    f.write_text(f"parameters:\n  - {row}\n  - {row}\n")
    with pytest.raises(parameters.ParameterError, match="appears twice"):
        parameters.load(f)


def test_update_replaces_only_the_block():
    text = f"# t\nbefore\n{parameters.BEGIN}\nold\n{parameters.END}\nafter\n"
    new = parameters.replace_block(text, "| new |\n")
    assert new == f"# t\nbefore\n{parameters.BEGIN}\n| new |\n{parameters.END}\nafter\n"
    with pytest.raises(parameters.ParameterError, match="marker"):
        parameters.replace_block("no markers", "x")
