"""Values the workflow's rules pass through `params:` without making them rerun triggers.

A rule names everything its `shell:` command uses in its own directives (input, output, log,
params), not as module globals (what `snakemake --lint` asks). Some of those values were never
rerun triggers and stay none, so that the workflow reruns what it reran before and nothing more.
Snakemake records a job's params (the values of builtin types only: str, int, list, ...) and
reruns a job whose recorded params differ (its `params` rerun trigger). As a str param, the
interpreter's path (rules/common.smk, PY), which differs between machines and installations (a
venv, another host), would redo a whole results tree, DEM runs included, for a changed path;
the scale's folders and name are part of every output's path already; the convergence section
(rules/convergence.smk) was never one either.

`unrecorded(value)` wraps such a value: it formats into the shell command as its text (`{x}` and
`{x:q}` as for a str), and, being no builtin type, stays out of the recorded params. Making them
triggers after all is a one-line change (`unrecorded` returning its argument).
tests/workflow/test_rule_logs_params.py checks both sides on the Snakemake that runs the tests.
"""


class Unrecorded:
    """A shell value in `params:` that Snakemake does not record (see the module's text)."""

    __slots__ = ("text",)

    def __init__(self, value):
        self.text = str(value)

    def __str__(self):
        return self.text

    def __format__(self, spec):
        return format(self.text, spec)

    def __repr__(self):
        return f"unrecorded({self.text!r})"

    def __eq__(self, other):
        return isinstance(other, Unrecorded) and other.text == self.text

    def __hash__(self):
        return hash(self.text)


def unrecorded(value):
    """`value` as a params entry that is no rerun trigger."""
    return Unrecorded(value)
