"""Plain-words refusals of a workflow config's unsafe values, before the schema's own check.

The schema (workflow/schemas/config.schema.yaml) holds every path-valued key (`results`,
`vibro`, `lmp`, `dem.base`, the two-block `base` paths, ...) to letters, digits and / . _ -
(definitions.path), names (`scale`, `slurm.account`, a preparation) to letters, digits, _ and -
(definitions.name), and dotted override keys to identifiers. The rules quote what they put into
shell commands as well; this module says which key holds which value, and why, in one line each,
where Snakemake's validation would print a JSON-schema trace.
"""
from pathlib import Path

import jsonschema
import yaml

SCHEMA = Path(__file__).resolve().parents[2] / "schemas" / "config.schema.yaml"

WHY = {
    "path": "a path the workflow's commands use may hold only letters, digits and / . _ - "
            "(and not start with -): no spaces, quotes, ; $ ` or other shell characters",
    "name": "a name may hold only letters, digits, _ and - (and start with a letter or digit)",
    "key": "an override key is dotted identifiers (letters, digits, _), e.g. output.observe_every",
}


def _pattern_errors(error):
    if error.validator == "pattern":
        yield error
    for sub in error.context or ():
        yield from _pattern_errors(sub)


def _dotted(path):
    return ".".join(str(p) for p in path) or "(top level)"


def unsafe_values(config, schema_path=SCHEMA):
    """One line per value of `config` that breaks a character rule of the schema (empty when
    none), naming the key, the value and what is allowed."""
    schema = yaml.safe_load(Path(schema_path).read_text())
    validator = jsonschema.Draft7Validator(schema)
    lines, seen = [], set()
    for top in validator.iter_errors(config):
        for e in _pattern_errors(top):
            path = list(e.absolute_path)
            if "propertyNames" in e.absolute_schema_path:
                what, key = "key", f"{_dotted(path)}.{e.instance}" if path else str(e.instance)
                text = f"config key {key!s}: the name {e.instance!r} is refused: {WHY['key']}"
                if "preparations" in path:
                    text = (f"config key {key}: the preparation name {e.instance!r} is refused: "
                            "letters and digits only (it names files and a wildcard)")
            else:
                key = _dotted(path)
                what = "name" if e.schema.get("pattern", "").startswith("^[A-Za-z0-9][") else "path"
                text = f"config key {key} = {e.instance!r} is refused: {WHY[what]}"
            if text not in seen:
                seen.add(text)
                lines.append(text)
    return lines
