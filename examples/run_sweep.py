"""A small Monte Carlo sweep: seeds x methods for one case, on a Dask LocalCluster.

    python examples/run_sweep.py                        # Case 1, methods 1 and 4, seeds 1..4
    python examples/run_sweep.py --seeds 10 --stop 100 --out sweep.parquet
    python examples/run_sweep.py --inline               # in this process, without Dask

The workers import the installed `odin_fmu` package; each keeps one CoSim and reuses it.
"""

import argparse

from odin_fmu import sweep


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--case", type=int, default=1, choices=[1, 2])
    ap.add_argument("--methods", type=int, nargs="+", default=[1, 4])
    ap.add_argument("--seeds", type=int, default=4, help="seeds 1..N")
    ap.add_argument("--stop", type=float, default=20.0)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--inline", action="store_true", help="no Dask: run in this process")
    ap.add_argument("--out", default=None, help="also write the table (.parquet or .csv)")
    a = ap.parse_args(argv)

    runs = sweep.make_runs(seeds=range(1, a.seeds + 1), methods=a.methods, cases=[a.case], stop=a.stop)
    df = sweep.sweep(
        runs, "inline" if a.inline else None, n_workers=a.workers, progress=False, out=a.out
    )  # a pandas DataFrame, one row per run

    print(df.groupby("method_name")[["scis_total", "sscs", "funnel_margin"]].mean())
    info = df.attrs["sweep"]
    print(f"{info['n_runs']} runs, {info['runs_per_s']:.2f} runs/s, {info['n_failed']} failed")
    return df


if __name__ == "__main__":
    main()
