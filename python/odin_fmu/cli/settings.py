"""`python -m odin_fmu.cli.settings [--check] [FILE]`: regenerate the generated tables of
docs/identification.md from `odin_fmu.identify.settings` and `odin_fmu.identify.space` (default),
or with --check fail if they are stale.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from .. import paths
from ..identify.settings import render


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0].strip("`"))
    ap.add_argument("--check", action="store_true")
    ap.add_argument(
        "file",
        nargs="?",
        type=Path,
        default=(paths.repo_root() or Path.cwd()) / "docs" / "identification.md",
    )
    a = ap.parse_args(argv)
    old = a.file.read_text()
    new = render(old)
    if a.check:
        if new != old:
            print(f"{a.file}: generated tables are stale; run python -m odin_fmu.cli.settings")
            return 1
        return 0
    a.file.write_text(new)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
