"""The closed loop as an SSP package (Modelica Association, System Structure and
Parameterization), once per FMI version of the FMUs:

    dist/OdinClosedLoop.ssp        SSP 1.0, the FMI 2.0 FMUs of dist/         build(), --fmi 2
    dist/fmi3/OdinClosedLoop.ssp   SSP 2.0, the FMI 3.0 FMUs of dist/fmi3/    build(fmi=3), --fmi 3

SSP 1.0 cannot hold the FMI 3.0 FMUs: it knows FMI 1.0 and 2.0 only, its connector types are
FMI 2.0's (Real, Integer, ...) and its connectors are scalars, while the FMI 3.0 `u`, `u_s` and
`sigma_r` are arrays. SSP 2.0 adds FMI 3.0's types (Float64, Int32, ...; in the .ssd and the
.ssv) and array connectors (`ssc:Dimension size`); a connection without `startIndices` /
`endIndices` joins two whole arrays. SSP 2.0 keeps SSP 1.0's XML namespaces
(`http://ssp-standard.org/SSP1/...`, the targetNamespace of its XSDs); the root elements'
`version` ("1.0" or "2.0") tells the two apart.

    odin-fmu ssp build [--fmi 3]            # the package from dist/*.fmu (dist/fmi3/*.fmu)
    odin-fmu ssp validate [--fmi 3]         # against the XSDs of each entry's SSP version
    odin-fmu ssp run dist/OdinClosedLoop.ssp --case 1 [--seed 1 --stop 10 --compare]
    odin-fmu ssp run --fmi 3 --guided --compare                    # SSP 2.0, CoSim(fmi=3)
    odin-fmu ssp fmpy dist/OdinClosedLoop.ssp --case 1 --stop 10   # fmpy.ssp (SSP 1.0), compared

    from odin_fmu import ssp
    ssp.build("dist/OdinClosedLoop.ssp")
    ssp.build("dist/fmi3/OdinClosedLoop.ssp", fmi=3)
    res = ssp.run("dist/OdinClosedLoop.ssp", case=2, stop=10.0)   # an odin_fmu.Result
    res = ssp.run("dist/OdinClosedLoop.ssp", case=ssp.GUIDED)     # the reference from outside
    res = ssp.run("dist/fmi3/OdinClosedLoop.ssp", case=2)         # the FMI 3.0 FMUs, same bits

Modules: `layout` (names, namespaces, entries of the archive, which SSP version for which FMI
version), `build` (writing either package: one writer, the version and the types follow from
the FMUs), `read` (parsing an .ssd and its bindings, schema validation), `run` (a package on
odin_fmu's master, and fmpy's own SSP master for comparison); the command line `odin-fmu ssp` is
`odin_fmu.cli.ssp`.

Schemas: the SSP 1.0 XSDs as fmpy ships them (fmpy/ssp/schema), the SSP 2.0 XSDs as
pyssp-standard ships them (pyssp_standard/resources/ssp2; requirements.txt). `validate` checks
each entry against the XSDs of the version it declares.

Archive, the same entries in both packages (in this order, all stored uncompressed, timestamps
1980-01-01 00:00, mode 0644, so the file is a pure function of the three FMUs' bytes):

    SystemStructure.ssd                  default variant: Case 1 (name "OdinClosedLoop")
    Case2.ssd                            variant: Case 2 (name "OdinClosedLoop_Case2")
    Guided.ssd                           variant: Case 1, the reference from a third component
                                         (name "OdinClosedLoop_Guided")
    resources/Case1_plant.ssv            ssv:ParameterSet "Case1_plant"
    resources/Case1_ctrl.ssv             ssv:ParameterSet "Case1_ctrl"
    resources/Case2_plant.ssv            ssv:ParameterSet "Case2_plant"
    resources/Case2_ctrl.ssv             ssv:ParameterSet "Case2_ctrl"
    resources/Guided_plant.ssv           ssv:ParameterSet "Guided_plant" (as Case1_plant)
    resources/Guided_ctrl.ssv            ssv:ParameterSet "Guided_ctrl": Case 1, reference = 2
    resources/Guided_guidance.ssv        ssv:ParameterSet "Guided_guidance": the paper's helix
    resources/OdinAuv.fmu                the plant, byte for byte the one in dist/ (dist/fmi3/)
    resources/RegionTrackingController.fmu
    resources/OdinGuidance.fmu           the guidance (the paper's trajectory as outputs)

Each .ssd holds one system `OdinClosedLoop` with components of type
application/x-fmu-sharedlibrary (implementation CoSimulation): `plant` (resources/OdinAuv.fmu)
and `ctrl` (resources/RegionTrackingController.fmu), and in Guided.ssd `guidance`
(resources/OdinGuidance.fmu). Their connectors are the public interface
of docs/interface.md with the FMU's causality as `kind` and the FMU variable's type (SSP 1.0:
ssc:Real with the FMU's unit, ssc:Integer, ...; SSP 2.0: ssc:Float64 with the unit, ssc:Int32,
...); the 20 connections are exactly docs/interface.md's wiring,
plant.eta_meas[i] -> ctrl.eta_meas[i], plant.nu_meas[i] -> ctrl.nu_meas[i] (i = 1..6) and
ctrl.u[j] -> plant.u[j] (j = 1..8); Guided.ssd adds 18, guidance.eta_d[i] -> ctrl.eta_d_in[i],
guidance.eta_d_dot[i] -> ctrl.eta_d_dot_in[i], guidance.eta_d_ddot[i] -> ctrl.eta_d_ddot_in[i],
and binds the controller's `reference` = 2. In the SSP 2.0 package the FMI 3.0 arrays are one
connector each (`u` with `<ssc:Dimension size="8"/>`, and `u_s`) and the commands one
connection, ctrl.u -> plant.u (13 connections, 31 in Guided.ssd; `read.element_connections`
gives the same 20 and 38 element by element); the pose-like vectors stay six scalars, as in the
FMUs. DefaultExperiment is 0..100 s; neither SSP version has a step size there, so the master's
(0.01 s) and its algorithm are an annotation of type `org.odin-fmu.master`.

Parameters: one ParameterBinding on each component,
`source="resources/CaseN_<component>.ssv"`, with the FMU's own variable names (`noise_seed`,
`k1`, ...; SSP 1.0 and 2.0, SSD, ParameterBindings), typed as the variables (ssv:Real,
ssv:Integer in SSP 1.0; ssv:Float64, ssv:Int32 in SSP 2.0). Component bindings rather than one system binding
with hierarchical names: libcosim applies only the former. The two files of a case are a
complete set: the controller's Case 1 values are the FMU's start values (docs/interface.md:
defaults are Case 1), Case N applies `odin_fmu.CASES[N]`; the controller's `method` = 1 and the
plant's `noise_seed` = 1 (the master's defaults). Case 1 is the default because
SystemStructure.ssd binds it; Case 2 is selected as the variant Case2.ssd (SSP 1.0,
Packaging: further .ssd files at the root are variants of the default SystemStructure.ssd; a
tool that knows no variants sees Case 1).

`build` (CLI) first runs `odin_fmu.paths.build_fmus()` (cargo, if the FMUs are stale) unless
`--no-build`; the package copies the FMUs, so build it again whenever they change. `build`
refuses FMUs of another FMI version than `fmi` asks for.

Running (`run`): the .ssd is parsed (components, connectors, connections, bindings, experiment),
the FMUs are taken from the archive, their FMI version picks the master (`CoSim(fmi=2)` or
`CoSim(fmi=3)`, which drives FMI 3.0 through `odin_fmu.slave3`), the connectors must match the
FMUs' variables (kind, type, an array's size), the connections element by element must be
exactly the wiring that `odin_fmu.CoSim` implements (read off its value-reference tables; with a
guidance component, CoSim with that guidance FMU; connections of parts of arrays,
`startIndices` / `endIndices`, are refused), the bound values become CoSim.run's arguments
(`plant.noise_seed` -> seed, `ctrl.method` -> method, the rest -> plant_params / ctrl_params /
guidance_params; no case defaults on top), and `CoSim.run` is the master. With the same FMUs,
seed and step the result is bitwise the one of `odin_fmu.run(case=N, seed=seed)` (Guided:
of `CoSim(..., guidance_fmu=...).run(case=1)`). The SSP 2.0 package's runs are bitwise those of
`CoSim(fmi=3)` and of the SSP 1.0 package (python/tests/package/test_ssp.py).

Who reads which package: the SSP 1.0 package, odin_fmu.ssp, libcosim (python/tests/package/
test_outside_importers.py) and fmpy's `simulate_ssp`, which runs SystemStructure.ssd with another
coupling scheme (see `run`: `fmpy_run`, `fmpy_scheme`, and python/tests/package/test_three_masters.py);
the SSP 2.0 package, odin_fmu.ssp (fmpy 0.3.32's SSP master validates against the SSP 1.0 XSDs
and drives FMI 1.0 and 2.0 FMUs only, and `fmpy_run` refuses the package; libcosim 0.0.6's FMI
Library reads no FMI 3.0).
"""

from __future__ import annotations

from .build import build, case_parameters, ssd_xml, ssp_version, ssv_xml, wiring_names
from .layout import (
    CTRL,
    CTRL_CONNECTORS,
    CTRL_PARAMETERS,
    GUIDANCE,
    GUIDANCE_CONNECTORS,
    GUIDANCE_PARAMETERS,
    GUIDED,
    GUIDED_CTRL_CONNECTORS,
    PLANT,
    PLANT_CONNECTORS,
    SSP_VERSION,
    SYSTEM,
    VARIANTS,
    components,
    default_ssp,
    fmi_of,
    fmu_dir,
    fmu_entry,
    ssv_entry,
    variant,
)
from .read import (
    SCHEMA_OF,
    SCHEMA_PACKAGE,
    Component,
    Connector,
    SystemSpec,
    element_connections,
    read,
    schema_dir,
    schemas,
    validate,
)
from .run import (
    SspSim,
    bitwise_equal,
    cosim_wiring,
    fmpy_compare,
    fmpy_run,
    fmpy_scheme,
    fmpy_steps,
    run,
)

__all__ = [
    "CTRL",
    "CTRL_CONNECTORS",
    "CTRL_PARAMETERS",
    "GUIDANCE",
    "GUIDANCE_CONNECTORS",
    "GUIDANCE_PARAMETERS",
    "GUIDED",
    "GUIDED_CTRL_CONNECTORS",
    "PLANT",
    "PLANT_CONNECTORS",
    "SCHEMA_OF",
    "SCHEMA_PACKAGE",
    "SSP_VERSION",
    "SYSTEM",
    "VARIANTS",
    "Component",
    "Connector",
    "SspSim",
    "SystemSpec",
    "bitwise_equal",
    "build",
    "case_parameters",
    "components",
    "cosim_wiring",
    "default_ssp",
    "element_connections",
    "fmi_of",
    "fmpy_compare",
    "fmpy_run",
    "fmpy_scheme",
    "fmpy_steps",
    "fmu_dir",
    "fmu_entry",
    "read",
    "schema_dir",
    "schemas",
    "ssd_xml",
    "ssp_version",
    "ssv_entry",
    "ssv_xml",
    "validate",
    "variant",
    "run",
    "wiring_names",
]
