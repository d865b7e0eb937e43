"""`python -m odin_fmu.cli.choose`: compare reproductions against the paper, best first
(odin_fmu.identify.choose).

    python -m odin_fmu.cli.choose results/choose/*
"""

from __future__ import annotations

import argparse
from pathlib import Path

from ..identify import choose as library
from ..identify.choose import assess, candidate_violations, choose, markdown


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=library.__doc__.split("\n\n")[0])
    ap.add_argument("dirs", nargs="+", type=Path)
    ap.add_argument("--case", type=int, default=1)
    a = ap.parse_args(argv)
    results = sorted((assess(d, a.case) for d in a.dirs), key=lambda r: r["joint"])
    print(markdown(results))
    best = choose(results)
    print(
        f"chosen: {best['name']} (joint fit {best['joint']:.3f})"
        if best
        else "no candidate keeps every ordering claim"
    )
    for r in results:
        bad = candidate_violations(r["args"])
        if bad:
            print(f"{r['name']}: changes stated settings: {bad}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
