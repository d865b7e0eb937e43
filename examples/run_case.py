"""Run one case of the paper (doi 10.3390/jmse11112119, Section 4.1) and print its metrics.

    python examples/run_case.py                       # Case 2, proposed method, seed 1, 100 s
    python examples/run_case.py --case 1 --method 3 --stop 20 --plot errors.png

The FMUs come from dist/ of the checkout (or ODIN_DIST); build them first with
`cargo run -p fmu-build`.
"""

import argparse

from odin_fmu import METHODS, CoSim, metrics


def main(argv=None) -> dict:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", type=int, default=2, choices=[1, 2])
    ap.add_argument("--method", type=int, default=1, choices=sorted(METHODS))
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--stop", type=float, default=100.0)
    ap.add_argument("--plot", default=None, help="write the tracking errors to this PNG")
    a = ap.parse_args(argv)

    with CoSim() as cs:  # both FMUs instantiated once; cs.run again reuses them
        res = cs.run(case=a.case, method=a.method, seed=a.seed, stop=a.stop)

    m = metrics.summarize(res)  # SCIS, SSCS, funnel margin, ... as one dict
    print(res)
    print(
        f"SCIS total {m['scis_total']:,.0f} N, SSCS {m['sscs']:.2f} 1e7 N^2, "
        f"funnel margin {m['funnel_margin']:.3f} (< 1: inside the funnel)"
    )
    print("final pose eta =", res.eta[-1].round(3), " desired eta_d =", res.eta_d[-1].round(3))

    if a.plot:
        from odin_fmu.figures import fig_errors  # needs the `plot` extra (matplotlib)

        fig_errors(res, a.plot)
        print("wrote", a.plot)
    return m


if __name__ == "__main__":
    main()
