"""The tiers (python/tests/conftest.py): the markers each test gets by path and name, what
`scripts/test --quick` selects, and that the tests never build the FMUs."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

from odin_fmu import paths

ROOT = Path(__file__).resolve().parents[3]
QUICK = re.search(r'pytest_tier=\(-m "([^"]+)"\)', (ROOT / "scripts" / "test").read_text())[1]


def collect(*args):
    """(node id, marker names) of the tests pytest collects with `args`."""
    code = (
        "import sys, pytest\n"
        "class P:\n"
        "    def pytest_collection_finish(self, session):\n"
        "        for i in session.items:\n"
        "            print('ITEM', i.nodeid, ','.join(sorted(m.name for m in i.iter_markers())))\n"
        "sys.exit(pytest.main(sys.argv[1:], plugins=[P()]))\n"
    )
    r = subprocess.run(
        [sys.executable, "-c", code, "-q", "--collect-only", "-p", "no:cacheprovider", *args],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode in (0, 5), r.stdout[-3000:] + r.stderr[-3000:]
    return dict(line.split(" ", 2)[1:] for line in r.stdout.splitlines() if line.startswith("ITEM "))


def test_markers_come_from_the_rules_and_quick_leaves_out_the_tools_and_rebuilds():
    every = collect("python/tests")
    quick = collect("-m", QUICK, "python/tests")
    assert QUICK == "not slow and not rebuild and not toolchain"
    marks = {k: set(v.split(",")) for k, v in every.items()}

    def having(file, name=""):
        return [m for k, m in marks.items() if k.startswith(file) and name in k]

    assert all({"rebuild", "slow"} <= m for m in having("python/tests/fmu/test_reproducible.py"))
    assert all({"wine", "cross", "toolchain"} <= m for m in having("python/tests/native/test_win64.py"))
    assert all({"valgrind", "toolchain"} <= m for m in having("python/tests/native/test_hostile_valgrind.py"))
    assert all({"qemu", "toolchain"} <= m for m in having("python/tests/native/test_fmi3_hosts.py", "qemu"))
    assert all("xmllint" in m for m in having("python/tests/fmu/test_package.py", "xsd"))
    assert all("chromium" in m for m in having("python/tests/package/test_report.py", "chromium"))
    assert having("python/tests/package/test_metrics.py") and not any(
        m & {"slow", "rebuild", "toolchain"} for m in having("python/tests/package/test_metrics.py")
    )
    assert all("slow" in m for m in having("python/tests/package/test_cosim.py", "reproduce_cli_quick"))
    # quick = every test without those three markers, and nothing else
    assert set(quick) == {k for k, m in marks.items() if not m & {"slow", "rebuild", "toolchain"}}
    assert len(quick) < len(every)


def test_the_tests_never_build_the_fmus(monkeypatch):
    # conftest sets ODIN_NO_BUILD for the session: a stale checkout dist/ is an error, not cargo.
    import os

    assert os.environ.get("ODIN_NO_BUILD") == "1"
    monkeypatch.delenv("ODIN_DIST", raising=False)
    monkeypatch.setattr(paths, "fmus_stale", lambda dist=None: True)
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: pytest.fail(f"ran {a}"))
    with pytest.raises(FileNotFoundError, match="ODIN_NO_BUILD is set: build them with `cargo run"):
        paths.build_fmus()
