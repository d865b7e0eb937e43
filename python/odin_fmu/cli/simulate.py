"""`odin-fmu simulate`: one co-simulation (odin_fmu.master), its wall time and metrics.

odin-fmu simulate --case 1 --method 1 --seed 1 --timing   # where the wall time goes
python -m odin_fmu.cli.simulate --fmi 3 --guidance
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

from .. import paths
from ..master import CASES, TIMES, CoSim, ffi_overhead


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The options of `odin-fmu simulate`."""
    ap.add_argument("--case", type=int, default=1, choices=sorted(CASES))
    ap.add_argument("--method", type=int, default=1)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--step", type=float, default=0.01)
    ap.add_argument("--repeat", type=int, default=3, help="timed runs after one warm-up")
    ap.add_argument("--timing", action="store_true", help="also run the instrumented loop")
    ap.add_argument(
        "--dist",
        type=Path,
        default=None,
        help="directory of the two FMUs (default: ODIN_DIST, else the checkout's dist/)",
    )
    ap.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs")
    ap.add_argument(
        "--fmi",
        type=int,
        default=2,
        choices=(2, 3),
        help="the standard: DIST/*.fmu (FMI 2.0) or DIST/fmi3/*.fmu (FMI 3.0)",
    )
    ap.add_argument(
        "--plant",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a plant parameter, e.g. --plant noise_enabled=false (repeatable)",
    )
    ap.add_argument(
        "--ctrl",
        action="append",
        default=[],
        metavar="NAME=VALUE",
        help="a controller parameter, e.g. --ctrl r5=1 (repeatable)",
    )
    ap.add_argument(
        "--times",
        choices=TIMES,
        default="computed",
        help="communication points t_k = k h (default) or t += h",
    )
    ap.add_argument(
        "--guidance",
        action="store_true",
        help="feed the controller's reference from OdinGuidance.fmu (reference = 2; "
        "DIST/fmi3/OdinGuidance.fmu with --fmi 3)",
    )
    return ap


def _assignments(items: list[str], option: str) -> dict[str, str]:
    """`NAME=VALUE` strings as a dict; the FMU's variable type converts the value."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        if not sep or not name:
            raise SystemExit(f"{option} {item!r}: expected NAME=VALUE")
        out[name.strip()] = value.strip()
    return out


def run(a: argparse.Namespace) -> int:
    """`odin-fmu simulate`: one case, its wall time and metrics."""
    from .. import metrics

    if not a.no_build:
        paths.build_fmus(dist=a.dist)
    overrides = dict(
        plant_params=_assignments(a.plant, "--plant"),
        ctrl_params=_assignments(a.ctrl, "--ctrl"),
        times=a.times,
    )
    guidance = None
    if a.guidance:  # the guidance FMU of the same standard
        guidance = paths.guidance_path(paths.dist_dir(a.dist) / "fmi3" if a.fmi == 3 else a.dist)
    with CoSim(dist=a.dist, guidance_fmu=guidance, fmi=a.fmi) as cs:
        print("methods:", cs.methods())
        # warm-up; a run the FMUs refuse (a bad parameter) ends here with their own message
        r = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, **overrides)
        walls = []
        for _ in range(a.repeat):
            r = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, **overrides)
            walls.append(r.wall_s)
        print(
            f"{len(r.t) - 1} steps: wall {min(walls):.3f} s best, {np.mean(walls):.3f} s mean of {a.repeat}"
        )
        if a.timing:
            r = cs.run(
                case=a.case, method=a.method, seed=a.seed, stop=a.stop, step=a.step, timing=True, **overrides
            )
            tm = r.timing
            print(
                "instrumented run (s): "
                + ", ".join(f"{k} {v:.4f}" for k, v in tm.items() if isinstance(v, float))
            )
            ov = ffi_overhead(cs)
            print(
                f"one empty ctypes call: {ov * 1e6:.2f} us "
                f"(x ~9 calls/step = {9 * ov * tm['steps']:.3f} s per run)"
            )
        m = metrics.summarize(r)
        print(
            f"SCIS total {m['scis_total']:.0f} N, SSCS {m['sscs']:.3f} 1e7 N^2, "
            f"funnel margin {m['funnel_margin']:.3f}"
        )
        ratio = np.abs(r.e) / r.rho[:, None]
        worst = ratio.max(axis=1)
        left = np.flatnonzero(worst > 1.0)
        print(
            f"max |e|/rho {worst.max():.4g} (at t = {r.t[int(worst.argmax())]:.2f} s), "
            + (
                f"first out of the funnel at t = {r.t[left[0]]:.2f} s, "
                if left.size
                else "the funnel holds, "
            )
            + f"max |tau_c| {np.abs(r.ctrl['tau_c']).max():.3g} N"
        )
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description="Run one co-simulation and report timings.")
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    sys.exit(main())
