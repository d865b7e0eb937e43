"""Build the closed loop as an SSP package, validate it, and run it.

    python examples/ssp_package.py                         # dist/OdinClosedLoop.ssp, Case 2, 10 s
    python examples/ssp_package.py --out results/loop.ssp --case 1 --stop 100
    python examples/ssp_package.py --fmi 3                 # dist/fmi3/OdinClosedLoop.ssp (SSP 2.0)

The package holds the three FMUs, the wiring and the parameters of Cases 1 and 2 (and a
guided variant, Guided.ssd, whose reference comes from the guidance FMU); running it on
odin_fmu's master gives bitwise the trajectory of `odin_fmu.run` with the same case and seed.
SSP 1.0 with the FMI 2.0 FMUs by default; `--fmi 3`: SSP 2.0 with the FMI 3.0 FMUs.
"""

import argparse

from odin_fmu import run, ssp


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--out", default=None, help="the .ssp to write (default dist/OdinClosedLoop.ssp)")
    ap.add_argument("--case", type=int, default=2, choices=[1, 2])
    ap.add_argument("--stop", type=float, default=10.0)
    ap.add_argument("--fmi", type=int, default=2, choices=[2, 3], help="3: dist/fmi3/*.fmu, SSP 2.0")
    a = ap.parse_args(argv)

    package = ssp.build(a.out, fmi=a.fmi)  # from the FMUs in dist/ or dist/fmi3/ (or ODIN_DIST)
    errors = {entry: errs for entry, errs in ssp.validate(package).items() if errs}
    print(package, "valid" if not errors else f"INVALID: {errors}")

    spec = ssp.read(package, ssp.variant(a.case))  # what the .ssd says
    print(f"{spec.ssd} (SSP {spec.version}): {sorted(spec.components)}, {len(spec.connections)} connections")

    res = ssp.run(package, case=a.case, stop=a.stop)  # the package on odin_fmu's master
    ref = run(case=a.case, seed=res.seed, stop=a.stop, fmi=a.fmi)  # the same run without the package
    diff = ssp.bitwise_equal(res, ref)
    print(res, "| same as odin_fmu.run:", "bitwise" if not diff else diff)
    return res, diff


if __name__ == "__main__":
    main()
