"""No function of the workflow's scripts over 80 lines without a comment saying why.

  python_function_size.py [ROOT ...]     (default: workflow/scripts; exit 1 on a finding)
  python_function_size.py --self-test    (a planted 90-line function must be reported)

A long function may stay if the line above its `def` (or the `def` line itself) carries a
comment starting `# long:` with the reason. The length counts from `def` to the function's last
line, decorators and docstring included, as clang-tidy's readability-function-size counts C++.
"""
import ast
import sys
import tempfile
from pathlib import Path

LIMIT = 80


def findings(root):
    out = []
    for path in sorted(Path(root).rglob("*.py")):
        text = path.read_text()
        lines = text.splitlines()
        for node in ast.walk(ast.parse(text, filename=str(path))):
            if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                continue
            length = node.end_lineno - node.lineno + 1
            if length <= LIMIT:
                continue
            here = lines[node.lineno - 1]
            above = lines[node.lineno - 2] if node.lineno >= 2 else ""
            if "# long:" in here or above.strip().startswith("# long:"):
                continue
            out.append(f"{path}:{node.lineno}: {node.name} is {length} lines (limit {LIMIT}; "
                       "split it, or say why above its def with '# long: <reason>')")
    return out


def self_test():
    with tempfile.TemporaryDirectory() as tmp:
        body = "\n".join(f"    x{k} = {k}" for k in range(90))
        Path(tmp, "planted.py").write_text(f"def planted():\n{body}\n")
        Path(tmp, "allowed.py").write_text(f"# long: a table spelled out\ndef allowed():\n{body}\n")
        found = findings(tmp)
        if len(found) != 1 or "planted" not in found[0]:
            print(f"self-test failed: {found}", file=sys.stderr)
            return 1
    print("python_function_size self-test: the planted function is reported, the argued one not")
    return 0


def main(argv):
    if argv[1:] == ["--self-test"]:
        return self_test()
    roots = argv[1:] or [str(Path(__file__).resolve().parents[2] / "workflow" / "scripts")]
    found = [f for r in roots for f in findings(r)]
    for f in found:
        print(f, file=sys.stderr)
    print(f"python_function_size: {len(found)} function(s) over {LIMIT} lines in "
          f"{', '.join(roots)}")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
