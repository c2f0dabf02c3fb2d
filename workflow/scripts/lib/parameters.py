"""The parameter table (reference/parameters.yaml): loading with checks, and its Markdown form.

README's "Parameters" section is this table between two marker lines; the report's LaTeX form is
written by report_inputs.py from the same rows.

The command line is workflow/scripts/parameters.py.
"""
from pathlib import Path

import yaml

FIELDS = ("group", "key", "value", "unit", "meaning", "source")
SOURCES = ("seed", "assumed")
BEGIN = ("<!-- parameters:begin (generated from reference/parameters.yaml by "
         "workflow/scripts/parameters.py --update-readme README.md; do not edit by hand) -->")
END = "<!-- parameters:end -->"
DATA = Path(__file__).resolve().parents[3] / "reference" / "parameters.yaml"


class ParameterError(ValueError):
    pass


def load(path):
    """The rows of the parameter file, checked: every field present, source seed or assumed,
    keys unique. Errors name the file, the row and the field."""
    path = Path(path)
    doc = yaml.safe_load(path.read_text())
    if not isinstance(doc, dict) or not isinstance(doc.get("parameters"), list):
        raise ParameterError(f"{path}: expected a mapping with a list 'parameters'")
    rows, seen = [], set()
    for i, row in enumerate(doc["parameters"]):
        where = f"{path}: parameters[{i}]"
        if not isinstance(row, dict):
            raise ParameterError(f"{where}: expected a mapping, got {row!r}")
        missing = [f for f in FIELDS if f not in row]
        unknown = sorted(set(row) - set(FIELDS))
        if missing:
            raise ParameterError(f"{where} ({row.get('key', '?')}): missing {', '.join(missing)}")
        if unknown:
            raise ParameterError(f"{where} ({row['key']}): unknown field(s) {', '.join(unknown)}")
        if row["source"] not in SOURCES:
            raise ParameterError(f"{where} ({row['key']}): source is {row['source']!r}, "
                                 f"expected one of {', '.join(SOURCES)}")
        if isinstance(row["value"], bool) or not isinstance(row["value"], (int, float, str)):
            raise ParameterError(f"{where} ({row['key']}): value {row['value']!r} is not a number "
                                 "or a text (quote on/off, which YAML reads as booleans)")
        if row["key"] in seen:
            raise ParameterError(f"{where}: key {row['key']!r} appears twice")
        seen.add(row["key"])
        rows.append({f: row[f] for f in FIELDS})
    return rows


def plain_number(value):
    """A value as short plain text: 6.1e+07 -> 6.1e7, 2e-4 -> 2e-4, 0.002 -> 0.002, 2600 -> 2600."""
    if isinstance(value, str):
        return value
    if isinstance(value, int):
        return str(value)
    if value != 0 and (abs(value) >= 1e5 or abs(value) < 1e-3):
        mant, exp = f"{value:.5e}".split("e")
        return f"{mant.rstrip('0').rstrip('.')}e{int(exp)}"
    return f"{value:.6g}"


def markdown(rows):
    lines = ["| group | key | value | unit | meaning | source |", "|---|---|---|---|---|---|"]
    for r in rows:
        cells = [r["group"], f"`{r['key']}`", plain_number(r["value"]), r["unit"], r["meaning"],
                 r["source"]]
        lines.append("| " + " | ".join(str(c).replace("|", "\\|") for c in cells) + " |")
    return "\n".join(lines) + "\n"


def readme_block(text, readme="README.md"):
    """The text between the marker lines of README (without the markers)."""
    if BEGIN not in text or END not in text:
        raise ParameterError(f"{readme}: marker lines of the parameter table not found "
                             f"(expected {BEGIN!r} ... {END!r})")
    return text.split(BEGIN, 1)[1].split(END, 1)[0].strip("\n") + "\n"


def replace_block(text, table, readme="README.md"):
    readme_block(text, readme)  # checks the markers
    head, rest = text.split(BEGIN, 1)
    tail = rest.split(END, 1)[1]
    return f"{head}{BEGIN}\n{table}{END}{tail}"
