"""Fixtures of the co-simulation tests, derived from the session fixture `dist`
(python/tests/conftest.py): the two FMU paths, and one CoSim shared by the tests that only run it."""

import pytest

from odin_fmu import paths
from odin_fmu.master import CoSim


@pytest.fixture(scope="session")
def fmus(dist):
    """(plant, controller) FMU paths in `dist`."""
    return paths.require_fmus(dist)


@pytest.fixture(scope="session")
def cosim(fmus):
    cs = CoSim(*fmus)
    yield cs
    cs.close()
