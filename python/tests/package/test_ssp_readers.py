"""What fmpy's own SSD reader (`fmpy.ssp.ssd.read_ssd`) reads of our SSP packages, beside
odin_fmu.ssp.read, which the package uses instead (its docstring says why). Each shortfall is
asserted, so that a fmpy which reads it fails here and the choice can be made again."""

import zipfile

import pytest
from fmpy.ssp.ssd import read_ssd

from odin_fmu import ssp


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    d = tmp_path_factory.mktemp("readers")
    return {fmi: ssp.build(d / f"fmi{fmi}.ssp", fmi=fmi) for fmi in (2, 3)}


def test_read_ssd_agrees_where_it_reads_the_ssp1_package(built):
    pkg = built[2]
    theirs, ours = read_ssd(str(pkg)), ssp.read(pkg)
    assert {c.name: c.source for c in theirs.system.elements} == {
        n: c.source for n, c in ours.components.items()
    }
    assert sorted(
        (c.startElement, c.startConnector, c.endElement, c.endConnector) for c in theirs.system.connections
    ) == sorted(ours.connections)
    for c in theirs.system.elements:  # the component bindings, with the .ssv's values
        bound = {
            p.name: (p.type, p.value)
            for b in c.parameterBindings
            for s in b.parameterValues
            for p in s.parameters
        }
        assert bound == ours.parameters[c.name]
        assert {k.name: k.kind for k in c.connectors} == {
            n: k.kind for n, k in ours.components[c.name].connectors.items()
        }


def test_read_ssd_falls_short_where_the_docstring_says(built):
    pkg = built[2]
    theirs, ours = read_ssd(str(pkg)), ssp.read(pkg)
    variants = [n for n in zipfile.ZipFile(pkg).namelist() if n.endswith(".ssd")]
    assert variants == ["SystemStructure.ssd", "Case2.ssd", "Guided.ssd"]
    assert ssp.read(pkg, "Case2.ssd").parameters  # ours reads every variant; read_ssd has no such argument
    c = theirs.system.elements[0]
    assert (
        not hasattr(c.connectors[0], "type") and ours.components[c.name].connectors[c.connectors[0].name].type
    )
    assert c.implementation is None and ours.components[c.name].implementation == "CoSimulation"
    assert theirs.defaultExperiment is None and (ours.start, ours.stop, ours.step) == (0.0, 100.0, 0.01)
    for validate in (True, False):
        with pytest.raises(Exception, match="Failed to validate"):
            read_ssd(str(built[3]), validate=validate)
    assert ssp.read(built[3]).version == "2.0"
