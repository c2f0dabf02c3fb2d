"""The parameter table (reference/parameters.yaml): loading with checks, and its Markdown form.

The command line for README's copy of the table (functions in lib/parameters.py):

    parameters.py [--data reference/parameters.yaml] --markdown          # print the table
    parameters.py [--data ...] --update-readme README.md                 # rewrite README's block
    parameters.py [--data ...] --check-readme README.md                  # exit 1 if it differs
"""
import argparse
import sys
from pathlib import Path

from lib.parameters import DATA, ParameterError, load, markdown, readme_block, replace_block


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--data", default=str(DATA))
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--markdown", action="store_true")
    g.add_argument("--update-readme", metavar="README")
    g.add_argument("--check-readme", metavar="README")
    a = p.parse_args(argv)
    table = markdown(load(a.data))
    if a.markdown:
        sys.stdout.write(table)
    elif a.update_readme:
        path = Path(a.update_readme)
        path.write_text(replace_block(path.read_text(), table, path))
    else:
        if readme_block(Path(a.check_readme).read_text(), a.check_readme) != table:
            print(f"{a.check_readme}: the parameter table differs from {a.data}; run "
                  f"workflow/scripts/parameters.py --update-readme {a.check_readme}",
                  file=sys.stderr)
            return 1
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except ParameterError as e:
        print(f"parameters.py: {e}", file=sys.stderr)
        sys.exit(2)
