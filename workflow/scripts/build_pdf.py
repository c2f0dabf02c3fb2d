"""Builds a LaTeX document with pdflatex into a temporary folder next to it and moves the PDF
into place only when every pass succeeded, so an interrupted or failed build leaves no
complete-looking PDF.

    build_pdf.py paper/report.tex --workdir results/smoke/report
                 --out results/smoke/report/report.pdf --log LOG [--passes 2]

pdflatex runs in WORKDIR (default: the document's folder; relative \\input and figure paths
resolve there, so one report.tex serves every scale's generated parts and figures) with
-interaction=nonstopmode -halt-on-error. On failure the error lines and the end of the LaTeX
log go to stderr and the whole log to LOG. Undefined references after the last pass are errors.
SOURCE_DATE_EPOCH is the commit time of HEAD (unless set) and the trailer ID is empty, so the
PDF's bytes repeat for the same sources and commit.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from lib.wfio import REPO


def source_date_epoch():
    if os.environ.get("SOURCE_DATE_EPOCH"):
        return os.environ["SOURCE_DATE_EPOCH"]
    try:
        out = subprocess.run(["git", "log", "-1", "--format=%ct"], cwd=REPO, capture_output=True,
                             text=True, timeout=30)
        if out.returncode == 0 and out.stdout.strip():
            return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        pass
    return "0"


def show_failure(log_text, why):
    errors = [ln for ln in log_text.splitlines()
              if ln.startswith("!") or re.match(r"^\S+:\d+: ", ln)]
    print(f"build_pdf: {why}", file=sys.stderr)
    if errors:
        print("build_pdf: errors:\n  " + "\n  ".join(errors[:20]), file=sys.stderr)
    print("build_pdf: end of the LaTeX log:\n" + "\n".join(log_text.splitlines()[-40:]),
          file=sys.stderr)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("tex")
    p.add_argument("--out", required=True)
    p.add_argument("--log", required=True)
    p.add_argument("--workdir", help="folder pdflatex runs in [the document's folder]")
    p.add_argument("--passes", type=int, default=2)
    p.add_argument("--pdflatex", default="pdflatex")
    a = p.parse_args(argv)

    tex = Path(a.tex).resolve()
    workdir = Path(a.workdir).resolve() if a.workdir else tex.parent
    out, log = Path(a.out).resolve(), Path(a.log).resolve()
    if shutil.which(a.pdflatex) is None:
        print(f"build_pdf: {a.pdflatex} not found; install TeX Live with tools/setup.sh "
              "(texlive-latex-base, texlive-latex-recommended, texlive-fonts-recommended, lmodern)",
              file=sys.stderr)
        return 1
    log.parent.mkdir(parents=True, exist_ok=True)
    out.parent.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, SOURCE_DATE_EPOCH=source_date_epoch(), FORCE_SOURCE_DATE="1")
    tmp = Path(tempfile.mkdtemp(prefix=f".{out.stem}.build.", dir=out.parent))
    try:
        cmd = [a.pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-file-line-error",
               # Paths relative to the folder pdflatex runs in: the log (which the deposit
               # keeps) then names no absolute path of this machine.
               f"-output-directory={os.path.relpath(tmp, workdir)}", f"-jobname={tex.stem}",
               f"\\pdftrailerid{{}}\\input{{{os.path.relpath(tex, workdir)}}}"]
        log_file = tmp / f"{tex.stem}.log"
        for n in range(1, a.passes + 1):
            run = subprocess.run(cmd, cwd=workdir, env=env, capture_output=True, text=True,
                                 errors="replace", timeout=300)
            text = log_file.read_text(errors="replace") if log_file.exists() else run.stdout
            shutil.copyfile(log_file, log) if log_file.exists() else log.write_text(text)
            if run.returncode != 0:
                show_failure(text, f"pdflatex pass {n} of {tex} failed (exit {run.returncode}); "
                             f"full log: {log}")
                return 1
        undefined = re.findall(r"LaTeX Warning: (?:Reference|Citation) `([^']+)' .*undefined", text)
        if undefined or "There were undefined references" in text:
            show_failure(text, f"undefined references in {tex}: "
                         f"{', '.join(sorted(set(undefined)))}")
            return 1
        pdf = tmp / f"{tex.stem}.pdf"
        if not pdf.exists():
            show_failure(text, f"pdflatex wrote no PDF for {tex}")
            return 1
        os.replace(pdf, out)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    print(f"build_pdf: wrote {out} ({out.stat().st_size} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
