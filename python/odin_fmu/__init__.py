"""odin-fmu: co-simulation of the ODIN AUV plant FMU and the region-tracking controller FMU
(doi 10.3390/jmse11112119) through fmpy, and the reproduction of the paper's Cases 1 and 2.

    from odin_fmu import CoSim, run
    res = run(case=2, method=1, seed=3)      # one 100 s run, FMUs from dist/ (odin_fmu.paths)
    with CoSim() as cs:                      # both instances kept, fmi2Reset between runs
        runs = [cs.run(case=1, seed=s) for s in range(1, 21)]

Modules: `slave` (one FMU for a fast master), `master` (the co-simulation: `CoSim`, `run`,
`Result`), `paths` (where the FMUs are), `metrics`, `paper` (the paper's Tables 1 and 2),
`sweep` (Dask sweeps), `tables` and `figures` (the reproduction's output), `reproduce`,
`gain_study`, `ssp` (the SSP 1.0 and 2.0 packages), `cli` (the `odin-fmu` command). The plant is
described in docs/model.md, the controller in docs/controller.md, the variables and the wiring
in docs/interface.md, the FMI conformance in docs/fmi.md, the whole in docs/architecture.md.
"""

from .master import CASES, METHODS, CoSim, Result, run
from .slave import CoSimError

__version__ = "0.1.0"

__all__ = ["CASES", "METHODS", "CoSim", "CoSimError", "Result", "__version__", "run"]
