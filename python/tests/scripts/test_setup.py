"""`scripts/setup --check [--all]`: it lists everything the quick start (or, with --all, the full
test run) needs from outside (Debian packages, Rust parts, the Python pins, the crates) with its
status, installs nothing, and exits non-zero when something is missing."""

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[3]
SETUP = ROOT / "scripts" / "setup"


def debian_packages():
    """The Debian packages scripts/setup --all declares (its DEBIAN_ALL array)."""
    block = re.search(r"^DEBIAN_ALL=\((.*?)^\)", SETUP.read_text(), re.S | re.M).group(1)
    return re.findall(r'^\s*"([a-z0-9.+-]+):', block, re.M)


def check(*args, path=None):
    env = None if path is None else dict(os.environ, PATH=path)
    r = subprocess.run(
        ["bash", str(SETUP), "--check", *args], cwd=ROOT, capture_output=True, text=True, timeout=300, env=env
    )
    status = {name: state for state, name in re.findall(r"^\s+(ok|missing)\s+(\S+)", r.stdout, re.M)}
    return r, status


BASE = ["cargo", "rustc", "rustfmt", "clippy", ".venv", "requirements.txt", "odin_fmu", "Cargo.lock"]
TARGETS = ["x86_64-pc-windows-gnu", "aarch64-unknown-linux-gnu"]


def test_check_lists_what_the_quick_start_needs_and_passes_here():
    r, status = check()
    assert r.returncode == 0, r.stdout + r.stderr
    for name in BASE:
        assert status.get(name) == "ok", f"{name} not reported ok:\n{r.stdout}"
    # The quick start needs no Debian package and no cross target, and some Python pins only.
    assert not set(status) & {*debian_packages(), *TARGETS}, r.stdout
    quick = int(re.search(r"all (\d+) pins hold \(the quick start's", r.stdout)[1])
    every = sum(
        1 for line in (ROOT / "requirements.txt").read_text().splitlines() if line.split("#")[0].strip()
    )
    assert 0 < quick < every
    r, status = check("--python")
    assert r.returncode == 0 and f"all {every} pins hold" in r.stdout, r.stdout


def test_check_all_lists_every_requirement_and_passes_here():
    r, status = check("--all")
    assert r.returncode == 0, r.stdout + r.stderr
    for name in [*debian_packages(), *TARGETS, *BASE]:
        assert status.get(name) == "ok", f"{name} not reported ok:\n{r.stdout}"
    assert {"libclang-dev", "chromium", "valgrind", "wine64", "qemu-user"} <= set(debian_packages())


def test_a_package_dpkg_does_not_know_counts_as_missing(tmp_path):
    # A dpkg-query that knows no package: --all reports every Debian package missing and fails;
    # the default asks dpkg for none and passes.
    (tmp_path / "dpkg-query").write_text("#!/bin/sh\nexit 1\n")
    (tmp_path / "dpkg-query").chmod(0o755)
    path = f"{tmp_path}{os.pathsep}{os.environ['PATH']}"
    r, status = check("--all", path=path)
    assert r.returncode == 1 and "something is missing" in r.stdout
    assert all(status.get(p) == "missing" for p in debian_packages()), r.stdout
    r, status = check(path=path)
    assert r.returncode == 0, r.stdout
    r = subprocess.run(["bash", str(SETUP), "--everything"], capture_output=True, text=True)
    assert r.returncode == 2 and "usage" in r.stderr


def test_each_debian_package_of_all_is_asked_of_dpkg_not_guessed_from_a_file():
    text = SETUP.read_text()
    assert "dpkg-query -W" in text
    assert not re.search(r"(ls|-e|-f)\s+/usr/lib", text), "a file test decides a package"
    for pkg in debian_packages():
        r = subprocess.run(["dpkg-query", "-W", "-f=${Status}", pkg], capture_output=True, text=True)
        assert r.stdout == "install ok installed", f"{pkg}: {r.stdout or r.stderr}"


def test_a_missing_or_wrong_pin_is_reported_with_its_name(tmp_path):
    req = tmp_path / "requirements.txt"
    req.write_text("# a comment\nnumpy==0.0.1\nno-such-package-odin==1.0\n")
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "check_requirements.py"), str(req)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 1
    assert "numpy==0.0.1 (have " in r.stdout and "no-such-package-odin==1.0 (have none)" in r.stdout
    r = subprocess.run(
        [sys.executable, str(ROOT / "scripts" / "check_requirements.py"), str(ROOT / "requirements.txt")],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stdout
