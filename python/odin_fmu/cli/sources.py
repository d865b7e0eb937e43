"""`python -m odin_fmu.cli.sources`: what each noise source contributes, from reproductions with
the sources switched on one by one (odin_fmu.identify.sources).
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..identify import sources
from ..identify.sources import table


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=sources.__doc__.split("\n\n")[0])
    ap.add_argument("sources", nargs="+", metavar="NAME=DIR")
    ap.add_argument("--case", type=int, default=1)
    a = ap.parse_args(argv)
    dirs = {}
    for item in a.sources:
        name, sep, d = item.partition("=")
        if not sep:
            raise SystemExit(f"{item!r}: expected NAME=DIR")
        dirs[name] = Path(d)
    print(table(dirs, a.case))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
