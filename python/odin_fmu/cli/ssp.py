"""`odin-fmu ssp`: build, validate and run the SSP packages (`--fmi 3`: the SSP 2.0 package of
the FMI 3.0 FMUs, dist/fmi3/OdinClosedLoop.ssp)."""

from __future__ import annotations

import argparse
import hashlib
import zipfile
from pathlib import Path

import numpy as np

from .. import master, paths
from ..master import CASES
from ..ssp.build import build
from ..ssp.layout import GUIDED, PLANT, SSP_VERSION, STEP, STOP, default_ssp, fmu_dir, variant
from ..ssp.read import read, schemas, validate
from ..ssp.run import SspSim, bitwise_equal, fmpy_compare, fmpy_run, fmpy_scheme


def add_arguments(ap: argparse.ArgumentParser) -> argparse.ArgumentParser:
    """The sub-commands of `odin-fmu ssp`: build, validate, run, fmpy."""
    sub = ap.add_subparsers(dest="ssp_cmd", required=True, metavar="{build,validate,run,fmpy}")
    fmi = dict(
        type=int,
        default=2,
        choices=sorted(SSP_VERSION),
        help="2: the SSP 1.0 package of the FMI 2.0 FMUs (dist/OdinClosedLoop.ssp, the "
        "default); 3: the SSP 2.0 package of the FMI 3.0 FMUs "
        "(dist/fmi3/OdinClosedLoop.ssp)",
    )
    b = sub.add_parser("build", help="write the .ssp from the FMUs")
    b.add_argument("--fmi", **fmi)
    b.add_argument("--out", type=Path, default=None, help="default: beside the FMUs (see --fmi)")
    b.add_argument("--no-build", action="store_true", help="do not rebuild stale FMUs first")
    v = sub.add_parser(
        "validate", help="validate the .ssd/.ssv entries against the XSDs of their SSP version"
    )
    v.add_argument("ssp", nargs="?", type=Path, default=None, help="default: see --fmi")
    v.add_argument("--fmi", **fmi)
    for name, hlp in (
        ("run", "run a variant on odin_fmu's master"),
        ("fmpy", "run through fmpy.ssp.simulate_ssp and compare with the master"),
    ):
        r = sub.add_parser(name, help=hlp)
        r.add_argument(
            "ssp",
            nargs="?",
            type=Path,
            default=None,
            help="default: see --fmi"
            if name == "run"
            else "default: dist/OdinClosedLoop.ssp (the SSP 1.0 package)",
        )
        if name == "run":  # fmpy's SSP master reads the SSP 1.0 package only
            r.add_argument("--fmi", **fmi)
        r.add_argument("--case", type=int, default=1, choices=sorted(CASES))
        r.add_argument("--stop", type=float, default=None)
        r.add_argument("--step", type=float, default=None)
        if name == "run":
            r.add_argument("--seed", type=int, default=None, help="instead of plant.noise_seed")
            r.add_argument("--ssd", default=None, help="an .ssd entry instead of --case")
            r.add_argument(
                "--guided",
                action="store_true",
                help=f"the variant {variant(GUIDED)} (Case 1, the reference from the guidance FMU)",
            )
            r.add_argument(
                "--compare", action="store_true", help="also run odin_fmu.run(case, seed) and compare bitwise"
            )
    return ap


def run(a: argparse.Namespace) -> int:
    """`odin-fmu ssp ...` with parsed options."""

    if a.ssp_cmd != "build" and a.ssp is None:
        a.ssp = default_ssp(getattr(a, "fmi", 2))
    if a.ssp_cmd == "build":
        if not a.no_build:
            paths.build_fmus(quiet=True)
        out = build(a.out, fmi=a.fmi)
        print(f"{out}: {out.stat().st_size} bytes, sha256 {hashlib.sha256(out.read_bytes()).hexdigest()}")
        with zipfile.ZipFile(out) as zf:
            for zi in zf.infolist():
                print(f"  {zi.file_size:>9}  {zi.filename}")
        return 0
    if a.ssp_cmd == "validate":
        try:
            xsds = schemas(a.ssp)
        except FileNotFoundError as exc:
            print(f"{exc}: not validated")
            return 2
        res = validate(a.ssp)
        for name, errs in res.items():
            print(f"{name}: {'valid' if not errs else 'INVALID'} ({xsds[name]})")
            for e in errs:
                print(f"    {e}")
        return 0 if not any(res.values()) else 1
    if a.ssp_cmd == "run":
        case = GUIDED if a.guided else a.case
        with SspSim(a.ssp, case=None if a.ssd else case, ssd=a.ssd or "SystemStructure.ssd") as s:
            spec = s.spec
            guidance = f", guidance = {s.guidance_name}" if s.guidance_name else ""
            print(
                f"{a.ssp}:{spec.ssd} ({spec.name}): plant = {s.plant_name}, controller = "
                f"{s.ctrl_name}{guidance}, {len(spec.connections)} connections = CoSim's wiring"
            )
            print(f"  arguments from the bindings: {s.arguments}")
            if spec.ignored:
                print(f"  ignored (no such element): {spec.ignored}")
            res = s.run(seed=a.seed, stop=a.stop, step=a.step)
        print(f"  {res}")
        print(f"  eta(t_end) = {np.array2string(res.eta[-1], precision=4)}")
        if a.compare:
            stop, step = float(res.t[-1]), a.step or spec.step or STEP
            d = fmu_dir(s.fmi)  # the FMUs of the package's FMI version
            guidance = paths.guidance_path(d) if s.guidance_name else None
            ref = master.run(
                case=1 if a.guided else a.case,
                seed=res.seed,
                stop=stop,
                step=step,
                guidance_fmu=guidance,
                fmi=s.fmi,
            )
            bad = bitwise_equal(res, ref)
            print(
                f"  master odin_fmu.run(case={1 if a.guided else a.case}, seed={res.seed}, "
                f"stop={stop:g}, step={step:g}{', guidance_fmu' if guidance else ''}, "
                f"fmi={s.fmi}) on {d}: "
                + ("bitwise equal (t and every output of every FMU)" if not bad else f"DIFFERENT: {bad}")
            )
            return 0 if not bad else 1
        return 0
    if a.ssp_cmd == "fmpy":
        stop, step = a.stop or STOP, a.step or STEP
        try:
            fm = fmpy_run(a.ssp, a.case, stop, step)
        except Exception as exc:  # report fmpy's error verbatim
            print(f"fmpy.ssp.simulate_ssp failed: {type(exc).__name__}: {exc}")
            return 1
        seed = int(read(a.ssp, variant(a.case)).parameters[PLANT]["noise_seed"][1])
        ref = master.run(case=a.case, seed=seed, stop=stop, step=step)
        print(f"fmpy.ssp.simulate_ssp: {len(fm)} rows, time {fm['time'][0]:g}..{fm['time'][-1]:.17g}")
        for k, x in fmpy_compare(fm, ref).items():
            print(f"  {k}: {x}")
        if a.case == 1:  # fmpy's own run is the package's Case 1 without bindings
            same = lambda x: all(np.array_equal(x[n], fm[n]) for n in x.dtype.names if n != "time")  # noqa: E731
            mine = fmpy_scheme(a.ssp, 1, stop, step, times="computed")
            print(
                "  fmpy's scheme on odin_fmu's Slaves at t_k = k h: "
                + ("bitwise fmpy" if same(mine) else "DIFFERENT from fmpy")
                + " (its summed times change nothing)"
            )
            started = fmpy_scheme(a.ssp, 1, stop, step, start="outputs")
            eta = np.stack([started[f"{PLANT}.eta[{i}]"] for i in range(1, 7)], axis=1)
            n = min(len(eta), len(ref.t) - 1)
            print(
                "  the same scheme started from the FMUs' outputs instead of zeros: "
                + ("bitwise the master" if np.array_equal(eta[:n], ref.eta[1 : n + 1]) else "DIFFERENT")
                + " (the zero start is the whole difference)"
            )
        return 0
    return 2


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    return run(add_arguments(ap).parse_args(argv))


if __name__ == "__main__":
    raise SystemExit(main())
