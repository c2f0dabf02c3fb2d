"""doc_commands.py's per-command timing: how a block splits into commands, that the commands
share one shell, and that a failing command is the one reported (no time) while the ones before
it carry their wall time."""
import subprocess

import doc_commands as dc  # tests/workflow is on sys.path (pytest, rootdir-relative imports)


def test_lines_continuations_and_comments():
    block = "a --x \\\n    --y\n# a comment\n\nb   # trailing note\nc\n"
    assert dc.commands(block) == ["a --x \\\n    --y", "b   # trailing note", "c"]


def test_compound_syntax_is_one_command():
    for block in ("for f in 1 2; do\n  echo $f\ndone\n", "cat <<EOF\nx\nEOF\n",
                  "if true; then\n  echo\nfi\n", "f() {\n  echo\n}\n"):
        assert dc.commands(block) == [block], block


def test_times_shared_state_and_the_failing_command(tmp_path):
    cmds = ["sleep 0.3", "X=3", 'test "$X" = 3', "false", "echo never"]
    times = tmp_path / "times.txt"
    run = subprocess.run(["bash", "-euo", "pipefail", "-c", dc.timed_script(cmds, times)],
                         capture_output=True, text=True)
    assert run.returncode == 1 and "never" not in run.stdout
    timed = dc.command_times(cmds, times)
    # sleep 0.3 lasts at least 0.3 s; the bound above only guards against a unit mix-up.
    assert 0.3 <= timed[0][1] < 30
    assert all(t is not None and t >= 0 for _, t in timed[1:3])
    assert [c for c, t in timed if t is None] == ["false", "echo never"]
