"""Runs the command blocks of README.md, workflow/README.md and docs/*.md, so the docs cannot rot.

    doc_commands.py BUILD/vibro [--list] [--only FILE]

Marker convention (README.md, "Tests of the documentation"): the line before a fenced block
without a language is one of
    <!-- cmd: run -->                 run the block as written
    <!-- cmd: twin                    run the lines up to --> instead (its smoke-sized twin)
    ... -->
    <!-- cmd: skip: REASON -->        do not run it
A command block without a marker is an error, so a new command cannot go untested by accident.
Blocks with a language (```yaml, ```python) are file examples and are not run.

The blocks run in a copy of the checkout (tracked and untracked-but-not-ignored files, as a
fresh clone plus local edits) next to the build, with build/ linked to the real build, from the
copy's root, each block with `bash -euo pipefail`, in document order. Each block's wall time is
printed, and under it the wall time of each of its commands (a line, with the lines its trailing
backslashes continue; a block with compound syntax or a here-document is timed as one). Exit 1
on the first failing block (its output and the command that failed are shown), 2 on a marker
error.
"""
import argparse
import os
import re
import shlex
import shutil
import subprocess
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
DOCS = ["README.md", "workflow/README.md"] + sorted(
    str(p.relative_to(REPO)) for p in (REPO / "docs").glob("*.md"))
MARKER = re.compile(r"<!--\s*cmd:\s*(run|skip|twin)\b(.*?)-->", re.S)


class MarkerError(ValueError):
    pass


def blocks(path, text):
    """(line, action, commands, detail) of every command block of a Markdown text."""
    out = []
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        m = re.match(r"^```(\S*)\s*$", lines[i])
        if not m:
            i += 1
            continue
        lang, start = m[1], i
        j = i + 1
        while j < len(lines) and not lines[j].startswith("```"):
            j += 1
        body = "\n".join(lines[start + 1:j])
        i = j + 1
        if lang:
            continue
        # The marker is the HTML comment that ends on the line just above the fence.
        before = "\n".join(lines[:start])
        mk = None
        for mk in MARKER.finditer(before):
            pass
        if mk is None or before[mk.end():].strip():
            raise MarkerError(f"{path}:{start + 1}: command block without a "
                              "<!-- cmd: run|twin|skip --> marker on the line before it")
        action, rest = mk[1], mk[2]
        if action == "run":
            out.append((start + 1, "run", body, ""))
        elif action == "twin":
            if not rest.strip():
                raise MarkerError(f"{path}:{start + 1}: 'cmd: twin' with no commands")
            out.append((start + 1, "twin", rest.strip("\n"), ""))
        else:
            reason = rest.lstrip(": ").strip()
            if not reason:
                raise MarkerError(f"{path}:{start + 1}: 'cmd: skip' needs a reason")
            out.append((start + 1, "skip", body, reason))
    return out


# Shell syntax that spans lines: a block holding any of it is timed as one command.
COMPOUND = re.compile(r"<<|^\s*(for|while|until|if|then|elif|else|fi|do|done|case|esac|function)\b"
                      r"|[{(]\s*$|^\s*[})]")


def commands(block):
    """The block's commands: its non-empty, non-comment lines, each joined with the lines its
    trailing backslashes continue; the whole block as one when it has compound syntax."""
    out, cur = [], ""
    for ln in block.splitlines():
        if not cur and (not ln.strip() or ln.lstrip().startswith("#")):
            continue
        cur = f"{cur}\n{ln}" if cur else ln
        if not ln.endswith("\\"):
            out.append(cur)
            cur = ""
    if cur:
        out.append(cur)
    if any(COMPOUND.search(ln) for ln in block.splitlines()):
        return [block]
    return out


def timed_script(cmds, times_path):
    """A bash script that runs `cmds` in one shell (state carries from one to the next) and
    appends "INDEX EPOCHREALTIME" to `times_path` before each command and after the last."""
    mark = 'printf "%s %s\\n" {} "$EPOCHREALTIME" >> ' + shlex.quote(str(times_path))
    lines = []
    for i, c in enumerate(cmds):
        lines += [mark.format(i), c]
    lines.append(mark.format(len(cmds)))
    return "\n".join(lines) + "\n"


def command_times(cmds, times_path):
    """(command, seconds or None) for each command: None for one that never finished."""
    stamps = {}
    if times_path.exists():
        for ln in times_path.read_text().splitlines():
            i, t = ln.split()
            stamps[int(i)] = float(t.replace(",", "."))  # a locale may print a comma
    return [(c, stamps[i + 1] - stamps[i] if i in stamps and i + 1 in stamps else None)
            for i, c in enumerate(cmds)]


def one_line(cmd, width=110):
    flat = " ".join(cmd.replace("\\\n", " ").split())
    return flat if len(flat) <= width else flat[:width - 3] + "..."


def copy_tree(build, work):
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    files = subprocess.run(["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           cwd=REPO, capture_output=True, check=True).stdout.split(b"\0")
    for f in files:
        if not f:
            continue
        src = REPO / os.fsdecode(f)
        if src.is_file():
            dst = work / os.fsdecode(f)
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
    (work / "build").symlink_to(build)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("vibro")
    p.add_argument("--list", action="store_true", help="print the blocks, run nothing")
    p.add_argument("--only", help="one document (path relative to the repository)")
    a = p.parse_args(argv)
    docs = [a.only] if a.only else DOCS
    try:
        todo = [(doc, *b) for doc in docs for b in blocks(doc, (REPO / doc).read_text())]
    except MarkerError as e:
        print(f"doc_commands: {e}", file=sys.stderr)
        return 2
    if a.list:
        for doc, line, action, cmds, detail in todo:
            print(f"{doc}:{line}: {action} {detail}\n{cmds}\n")
        return 0
    build = Path(a.vibro).resolve().parent
    work = build / "doc-tree"
    copy_tree(build, work)
    env = dict(os.environ, PATH=f"/usr/bin:{os.environ.get('PATH', '')}")
    total = time.monotonic()
    for doc, line, action, cmds, detail in todo:
        if action == "skip":
            print(f"doc_commands: {doc}:{line}: skipped ({detail})")
            continue
        each = commands(cmds)
        times_path = build / "doc-times.txt"
        times_path.unlink(missing_ok=True)
        t0 = time.monotonic()
        run = subprocess.run(["bash", "-euo", "pipefail", "-c", timed_script(each, times_path)],
                             cwd=work, env=env, capture_output=True, text=True, timeout=1200)
        dt = time.monotonic() - t0
        timed = command_times(each, times_path)
        if run.returncode != 0:
            failed = next((c for c, t in timed if t is None), cmds)
            print(f"doc_commands: FAIL {doc}:{line} ({action}, exit {run.returncode}, {dt:.0f} s):"
                  f"\n{cmds}\n--- the command that failed ---\n{failed}"
                  f"\n--- output ---\n{run.stdout[-6000:]}{run.stderr[-6000:]}",
                  file=sys.stderr)
            return 1
        print(f"doc_commands: {doc}:{line}: {action} ok in {dt:.1f} s")
        for c, t in timed:
            print(f"doc_commands:   {t:7.1f} s  {one_line(c)}")
    print(f"doc_commands: every block ran, {time.monotonic() - total:.0f} s in all")
    return 0


if __name__ == "__main__":
    sys.exit(main())
