"""argparse lives in `odin_fmu.cli` only: the library modules take plain values, and every
command line is a module of that package (odin_fmu/cli/__init__.py states the rule)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

import odin_fmu

PACKAGE = Path(odin_fmu.__file__).resolve().parent
IMPORTS_ARGPARSE = re.compile(r"^\s*(import\s+argparse\b|from\s+argparse\s+import\b)", re.M)


def _library_modules() -> list[Path]:
    return sorted(p for p in PACKAGE.rglob("*.py") if "cli" not in p.relative_to(PACKAGE).parts)


def test_no_library_module_imports_argparse():
    assert len(_library_modules()) > 30  # the walk found the package
    offenders = [
        str(p.relative_to(PACKAGE)) for p in _library_modules() if IMPORTS_ARGPARSE.search(p.read_text())
    ]
    assert offenders == [], f"argparse outside odin_fmu/cli: {offenders}"


def test_the_pattern_sees_both_forms_and_indented_imports():
    text = "def main():\n    import argparse\n"
    assert IMPORTS_ARGPARSE.search(text)
    assert IMPORTS_ARGPARSE.search("from argparse import ArgumentParser\n")
    assert not IMPORTS_ARGPARSE.search("# argparse lives in cli\nimport argparsex\n")


@pytest.mark.parametrize(
    "argv",
    [
        [],
        ["reproduce"],
        ["sweep"],
        ["gain-study"],
        ["ssp"],
        ["ssp", "build"],
        ["ssp", "validate"],
        ["ssp", "run"],
        ["ssp", "fmpy"],
        ["simulate"],
        ["identify"],
    ],
)
def test_every_subcommand_answers_help(argv):
    out = subprocess.run(
        [sys.executable, "-m", "odin_fmu", *argv, "--help"], capture_output=True, text=True, timeout=120
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("usage: odin-fmu")


@pytest.mark.parametrize(
    "module",
    [
        "simulate",
        "reproduce",
        "sweep",
        "gain_study",
        "ssp",
        "identify",
        "pareto",
        "choose",
        "sources",
        "settings",
    ],
)
def test_every_cli_module_runs_as_a_script(module):
    out = subprocess.run(
        [sys.executable, "-m", f"odin_fmu.cli.{module}", "--help"],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert out.returncode == 0, out.stderr
    assert "usage:" in out.stdout and "RuntimeWarning" not in out.stderr
