"""The `odin-fmu` command: one sub-command per task, each with the options of its module.

    odin-fmu reproduce [--quick | --seeds N] ...   # Tables 1, 2 and Figs. 3-8 (odin_fmu.reproduce)
    odin-fmu sweep --seeds 100 ...                 # Dask sweep to Parquet/CSV (odin_fmu.sweep)
    odin-fmu gain-study ...                        # r5 x r6 of the second filter (odin_fmu.gain_study)
    odin-fmu ssp {build,validate,run,fmpy} ...     # the SSP packages, 1.0 and 2.0 (odin_fmu.ssp)
    odin-fmu simulate --case 1 --timing            # one run and its timing (odin_fmu.master)
    odin-fmu identify ...                          # the paper's unstated settings (odin_fmu.identify)

`odin-fmu SUBCOMMAND --help` lists a sub-command's options.

The rule: argparse lives in this package only. Each command (group) is one module,
`odin_fmu.cli.NAME`, with `add_arguments(parser)`, `run(namespace)` and `main(argv)` (also
`python -m odin_fmu.cli.NAME`); the library modules it calls take plain values. The identify
group's tools outside the sub-command are modules here too: `python -m odin_fmu.cli.pareto`,
`.choose`, `.sources` and `.settings` (the generated tables of docs/identification.md).
"""

from __future__ import annotations

import argparse
import sys
from importlib import import_module

from .. import __version__

COMMANDS = {
    "reproduce": ("reproduce", "reproduce", "reproduce the paper's Tables 1, 2 and Figs. 3-8 into results/"),
    "sweep": ("sweep", "sweep", "Monte Carlo sweep of seeds x methods x cases x grids on Dask"),
    "gain-study": ("gain_study", "gain_study", "the second command filter's gains r5, r6 over a grid"),
    "ssp": ("ssp", "cli.ssp", "build, validate and run the SSP packages (1.0; --fmi 3: 2.0)"),
    "simulate": ("simulate", "master", "run one co-simulation and report its timing"),
    "identify": (
        "identify",
        "cli.identify",
        "identify the settings the paper leaves open from Table 1 (Case 1)",
    ),
}
"""Sub-command -> (its module in this package, the module of odin_fmu whose docstring describes
it, one line of help). Imported when the parser is made, so that `python -m odin_fmu.cli.NAME`
finds its module not yet imported."""


def parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="odin-fmu", description=__doc__.split("\n\n")[0])
    ap.add_argument("--version", action="version", version=f"odin-fmu {__version__}")
    sub = ap.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (cli_name, described, hlp) in COMMANDS.items():
        module = import_module(f"{__name__}.{cli_name}")
        doc = (import_module(f"odin_fmu.{described}").__doc__ or hlp).split("\n\n")[0]
        p = sub.add_parser(name, help=hlp, description=doc)
        module.add_arguments(p)
        p.set_defaults(_run=module.run)
    return ap


def main(argv=None) -> int:
    a = parser().parse_args(sys.argv[1:] if argv is None else argv)
    run = a._run
    del a._run, a.command  # the sub-command sees exactly its own options
    return run(a)


if __name__ == "__main__":
    sys.exit(main())
