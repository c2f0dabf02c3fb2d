"""The rules' logs and params (issue 22, item 3: `snakemake --lint` clean).

Every job that runs a program has a log under results/<scale>/logs/ (the deposit's beside its
folder) and sends its stderr there; no two jobs share a log. Values a shell command takes from
the workflow come through params, and those wrapped in lib.ruleparams.unrecorded (the
interpreter, the scale's folders and name, the convergence section) format like a str but are
no rerun trigger, as they were none as module globals; a plain param still is one."""
import re
import shutil
import subprocess

import pytest

from conftest import REPO, SCRIPTS, SNAKEMAKE, private_config

pytestmark = pytest.mark.skipif(not shutil.which(SNAKEMAKE), reason="Snakemake 7 not installed")

TARGETS = ["all", "deposit", "viewing", "convergence", "crosscheck", "verify", "publish",
           "figures"]
# Targets without an output file: they run whenever asked for, which a `log:` would stop
# (Snakemake 7.21 counts a log as a product), so their messages go to the terminal.
OUTPUTLESS_TARGETS = {"verify", "publish"}
STAMP = re.compile(r"\n\[[A-Z][a-z]{2} [A-Z][a-z]{2} [^\]\n]*\]\n")
ENDS = ("Job stats", "This was a dry-run", "The run involves")


def planned_jobs(text):
    """(rule, {field: value}, shell command) of each job a `snakemake -n -p` printed."""
    jobs = []
    for block in STAMP.split(text)[1:]:
        lines = block.split("\n")
        m = re.match(r"(?:local)?(?:rule|checkpoint) (\w+):$", lines[0])
        if not m:
            continue
        fields, i = {}, 1
        while i < len(lines) and lines[i].startswith("    "):
            key, _, value = lines[i].strip().partition(": ")
            fields[key] = value
            i += 1
        shell = []
        for line in lines[i:]:
            if line.startswith(ENDS):
                break
            if line.strip():
                shell.append(line)
        jobs.append((m.group(1), fields, "\n".join(shell)))
    return jobs


@pytest.mark.parametrize("scale", ["smoke", "quick"])
def test_every_job_that_runs_a_program_logs_its_stderr(scale, tmp_path):
    cfg = private_config(tmp_path, scale)
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", *TARGETS, "-F", "-n", "-p",
                        "--nolock", "--configfile", str(cfg)], cwd=REPO, capture_output=True,
                       text=True, timeout=300)
    assert r.returncode == 0, r.stdout[-2000:] + r.stderr[-2000:]
    jobs = planned_jobs(r.stdout)
    res = f"{tmp_path}/results/{scale}"
    with_shell = [(rule, f, sh) for rule, f, sh in jobs if sh]
    assert len(with_shell) > 100
    problems, seen = [], {}
    for rule, fields, shell in with_shell:
        log = fields.get("log")
        if rule in OUTPUTLESS_TARGETS:
            if log:
                problems.append(f"{rule}: an output-less target with a log never reruns")
            continue
        if not log:
            problems.append(f"{rule}: no log")
            continue
        where = f"{res}/deposit.log" if rule == "deposit" else f"{res}/logs/"
        if not log.startswith(where):
            problems.append(f"{rule}: log {log} not under {where}")
        # stderr into the log (build_pdf.py writes its own: --log)
        if not any(f"{how} {log}" in shell for how in ("2>", "2>>", "--log")):
            problems.append(f"{rule}: the command does not write its log {log}")
        if log in seen:
            problems.append(f"{rule}: log {log} also of {seen[log]}")
        seen[log] = rule
    assert problems == []


SNAKEFILE = f"""
import sys
sys.path.insert(0, {str(SCRIPTS)!r})
from lib.ruleparams import unrecorded

rule a:
    output: "a.txt"
    log: "a.log"
    params:
        quiet=unrecorded(config["quiet"]),
        loud=config["loud"],
    shell: "echo {{params.quiet:q}} {{params.loud:q}} > {{output:q}} 2> {{log:q}}"
"""


def test_an_unrecorded_param_formats_like_a_str_and_triggers_no_rerun(tmp_path):
    (tmp_path / "Snakefile").write_text(SNAKEFILE)

    def smk(quiet, loud, *args):
        return subprocess.run([SNAKEMAKE, "-c1", "--nolock", *args, "--config",
                               f"quiet={quiet}", f"loud={loud}"], cwd=tmp_path,
                              capture_output=True, text=True, timeout=120)

    r = smk("a b;c", "d")
    assert r.returncode == 0, r.stderr[-2000:]
    assert (tmp_path / "a.txt").read_text() == "a b;c d\n"   # quoted as one word, as a str is
    r = smk("other", "d", "-n")
    assert r.returncode == 0 and "Nothing to be done" in r.stdout + r.stderr, r.stdout
    r = smk("a b;c", "e", "-n")
    assert r.returncode == 0 and "rule a:" in r.stdout, r.stdout   # a plain param reruns


@pytest.mark.parametrize("target", sorted(OUTPUTLESS_TARGETS))
def test_an_outputless_target_runs_again_after_it_ran(target, tmp_path):
    # Snakemake skips a rule whose only product is a log that exists, or, in 7.21, even one
    # that does not: a dry run must still plan the target (verify's verdicts, publish's copy).
    cfg = private_config(tmp_path, "smoke")
    log = tmp_path / "results" / "smoke" / "logs" / f"{target}.log"
    log.parent.mkdir(parents=True)
    log.write_text("an earlier run\n")
    r = subprocess.run([SNAKEMAKE, "-s", "workflow/Snakefile", target, "-n", "--nolock",
                        "--allowed-rules", target, "--configfile", str(cfg)], cwd=REPO,
                       capture_output=True, text=True, timeout=300)
    assert re.search(rf"^(local)?rule {target}:$", r.stdout, re.M), r.stdout[-2000:]
