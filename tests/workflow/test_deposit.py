"""The deposit: MANIFEST.sha256 lists every file with its digest; .zenodo.json and CITATION.cff
against their schemas (and against each other, the LICENSE and the VERSION file); the deposit
check's version comparison and its warning about placeholder creators."""
import hashlib
import json
import re
import subprocess
import sys

import jsonschema
import pytest
import yaml

from lib import deposit
from conftest import REPO, SCRIPTS

ZENODO_SCHEMA = json.loads((REPO / "workflow/schemas/zenodo.schema.json").read_text())
CFF_SCHEMA = json.loads((REPO / "workflow/schemas/citation_cff.schema.json").read_text())
ZENODO = json.loads((REPO / ".zenodo.json").read_text())
CFF = yaml.safe_load((REPO / "CITATION.cff").read_text())


def errors(schema, doc):
    return [e.message for e in jsonschema.Draft7Validator(schema).iter_errors(doc)]


def fake_results(tmp_path):
    res = tmp_path / "results" / "smoke"
    for rel, text in {"twoblock/fig7.csv": "A,mu\n1,0.5\n", "tables/fig1_K_map.csv": "K\n1e-7\n",
                      "tables/sub/nested.csv": "x\n1\n", "logs/twoblock/fig7.log": "vibro 0.1.0\n",
                      "tables/.fig5.csv.partial.123": "half",
                      "crosscheck/table.csv": "case\nx\n"}.items():
        (res / rel).parent.mkdir(parents=True, exist_ok=True)
        (res / rel).write_text(text)
    fig = tmp_path / "figures"
    fig.mkdir()
    for ext in ("png", "pdf", "json"):
        (fig / f"fig7.{ext}").write_bytes(f"fake {ext}".encode())
    return res, fig


def build(tmp_path):
    res, fig = fake_results(tmp_path)
    out = res / "deposit"
    cmd = [sys.executable, str(SCRIPTS / "deposit.py"), "--out", str(out), "--root", str(tmp_path),
           "--file", f"data/twoblock/={res}/twoblock/fig7.csv",
           f"figures/={fig}/fig7.png", f"figures/={fig}/fig7.pdf", f"figures/={fig}/fig7.json",
           f"CITATION.cff={REPO}/CITATION.cff",
           "--glob", "data/tables=results/smoke/tables/**/*.csv",
           "runs/logs=results/smoke/logs/**/*.log",
           "runs/none=results/smoke/summaries/**/*",
           "--text", "README.txt=hello"]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    return out


def test_manifest_lists_every_file_with_its_digest(tmp_path):
    out = build(tmp_path)
    lines = (out / "MANIFEST.sha256").read_text().splitlines()
    listed = {}
    for ln in lines:
        digest, path = re.fullmatch(r"([0-9a-f]{64})  (\S.*)", ln).groups()  # sha256sum format
        listed[path] = digest
    files = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()}
    assert set(listed) == files - {"MANIFEST.sha256"}
    assert [ln.split("  ", 1)[1] for ln in lines] == sorted(listed)
    for path, digest in listed.items():
        assert hashlib.sha256((out / path).read_bytes()).hexdigest() == digest, path
    assert {"data/twoblock/fig7.csv", "data/tables/fig1_K_map.csv", "data/tables/sub/nested.csv",
            "runs/logs/twoblock/fig7.log", "figures/fig7.pdf", "README.txt"} <= set(listed)
    assert not [p for p in listed if ".partial" in p]          # half-written files stay out
    assert not [p for p in out.parent.iterdir() if ".partial" in p.name]


def test_manifest_checks_with_sha256sum(tmp_path):
    out = build(tmp_path)
    check = subprocess.run(["sha256sum", "-c", "--quiet", "MANIFEST.sha256"], cwd=out,
                           capture_output=True, text=True)
    assert check.returncode == 0, check.stdout + check.stderr
    (out / "README.txt").write_text("tampered")
    assert subprocess.run(["sha256sum", "-c", "--quiet", "MANIFEST.sha256"], cwd=out,
                          capture_output=True).returncode != 0


def test_missing_file_and_clashing_destinations_are_refused(tmp_path):
    res, _ = fake_results(tmp_path)
    with pytest.raises(deposit.DepositError, match="does not exist"):
        deposit.plan(files=[f"data/={res}/nothing.csv"])
    (tmp_path / "other").mkdir()
    (tmp_path / "other/fig7.csv").write_text("different")
    with pytest.raises(deposit.DepositError, match="two sources for data/fig7.csv"):
        deposit.plan(files=[f"data/={res}/twoblock/fig7.csv", f"data/={tmp_path}/other/fig7.csv"])


def test_zenodo_metadata_is_valid():
    assert errors(ZENODO_SCHEMA, ZENODO) == []


def test_zenodo_schema_catches_mistakes():
    bad = dict(ZENODO, upload_type="data")
    assert errors(ZENODO_SCHEMA, bad)
    assert errors(ZENODO_SCHEMA, {k: v for k, v in ZENODO.items() if k != "creators"})
    assert errors(ZENODO_SCHEMA, dict(ZENODO, creators=[{"affiliation": "x"}]))
    assert errors(ZENODO_SCHEMA, dict(ZENODO, keyword=["typo"]))
    assert errors(ZENODO_SCHEMA, dict(ZENODO, upload_type="publication"))   # needs publication_type
    assert errors(ZENODO_SCHEMA, dict(ZENODO, access_right="embargoed"))    # needs embargo_date
    assert errors(ZENODO_SCHEMA, dict(ZENODO, related_identifiers=[{"identifier": "10.1/x"}]))


def test_citation_cff_is_valid():
    assert errors(CFF_SCHEMA, CFF) == []


def test_citation_schema_catches_mistakes():
    for key in ("cff-version", "message", "title", "authors"):
        assert errors(CFF_SCHEMA, {k: v for k, v in CFF.items() if k != key}), key
    assert errors(CFF_SCHEMA, dict(CFF, **{"cff-version": "1.1.0"}))
    assert errors(CFF_SCHEMA, dict(CFF, authors=[{"affiliation": "nobody"}]))
    import datetime
    assert errors(CFF_SCHEMA, dict(CFF, **{"date-released": datetime.date(2026, 12, 13)}))


def test_metadata_agree_with_each_other_and_the_build():
    version = (REPO / "VERSION").read_text().splitlines()[0].strip()   # the one source
    assert deposit.repo_version() == version
    assert ZENODO["version"] == str(CFF["version"]) == version
    assert ZENODO["license"] == CFF["license"] == "MIT"
    assert (REPO / "LICENSE").read_text().startswith("MIT License")
    assert "vibro developers" in (REPO / "LICENSE").read_text()
    assert [c["name"] for c in ZENODO["creators"]] == [a["name"] for a in CFF["authors"]]


def deposit_with_metadata(tmp_path, zenodo, cff):
    """A deposit holding the given .zenodo.json and CITATION.cff (dicts), built by deposit.py."""
    src = tmp_path / "meta"
    src.mkdir()
    (src / ".zenodo.json").write_text(json.dumps(zenodo))
    (src / "CITATION.cff").write_text(yaml.safe_dump(cff))
    out = tmp_path / "deposit"
    cmd = [sys.executable, str(SCRIPTS / "deposit.py"), "--out", str(out), "--file",
           f".zenodo.json={src}/.zenodo.json", f"CITATION.cff={src}/CITATION.cff",
           "--text", "README.txt=hello"]
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    return out


def check_deposit(out):
    return subprocess.run([sys.executable, str(SCRIPTS / "deposit.py"), "--check", str(out)],
                          capture_output=True, text=True, timeout=60)


def test_check_warns_but_passes_while_the_creators_are_the_placeholder(tmp_path):
    assert [c["name"] for c in ZENODO["creators"]] == ["vibro developers"]  # as committed
    out = deposit_with_metadata(tmp_path, ZENODO, CFF)
    run = check_deposit(out)
    assert run.returncode == 0, run.stderr
    assert "warning" in run.stderr and "placeholder 'vibro developers'" in run.stderr
    assert ".zenodo.json" in run.stderr and "CITATION.cff" in run.stderr
    assert f"version {deposit.repo_version()}" in run.stdout


def test_check_is_quiet_once_the_creators_are_real_people(tmp_path):
    zenodo = dict(ZENODO, creators=[{"name": "Doe, Jane", "affiliation": "Somewhere"}])
    cff = dict(CFF, authors=[{"family-names": "Doe", "given-names": "Jane"}])
    run = check_deposit(deposit_with_metadata(tmp_path, zenodo, cff))
    assert run.returncode == 0, run.stderr
    assert "warning" not in run.stderr
    assert deposit.creator_warnings(tmp_path / "deposit") == []


def test_check_refuses_a_version_other_than_the_version_file(tmp_path):
    out = deposit_with_metadata(tmp_path, dict(ZENODO, version="9.9.9"), CFF)
    run = check_deposit(out)
    assert run.returncode == 1
    assert ".zenodo.json: version '9.9.9'" in run.stderr and "VERSION" in run.stderr
    other = tmp_path / "VERSION"
    other.write_text("9.9.9\n")
    problems = deposit.check(out, version_file=other)
    assert problems == [f"CITATION.cff: version {CFF['version']!r}, expected '9.9.9' "
                        "(the VERSION file)"]
