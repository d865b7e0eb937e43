"""`scripts/setup --check`: it lists everything the project needs from outside (Debian packages,
Rust parts, the Python pins, the crates) with its status, installs nothing, and exits non-zero
when something is missing."""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
SETUP = ROOT / "scripts" / "setup"


def debian_packages():
    """The Debian packages scripts/setup declares (its DEBIAN array)."""
    block = re.search(r"^DEBIAN=\((.*?)^\)", SETUP.read_text(), re.S | re.M).group(1)
    return re.findall(r'^\s*"([a-z0-9.+-]+):', block, re.M)


def test_check_lists_every_requirement_and_passes_here():
    r = subprocess.run(["bash", str(SETUP), "--check"], cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stdout + r.stderr
    status = {name: state for state, name in re.findall(r"^\s+(ok|missing)\s+(\S+)", r.stdout, re.M)}
    for name in [
        *debian_packages(),
        "cargo",
        "rustc",
        "rustfmt",
        "clippy",
        ".venv",
        "requirements.txt",
        "Cargo.lock",
    ]:
        assert status.get(name) == "ok", f"{name} not reported ok:\n{r.stdout}"
    assert "libclang-dev" in debian_packages(), "bindgen (fmi-sys) needs libclang-dev"


def test_each_debian_package_is_asked_of_dpkg_not_guessed_from_a_file():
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
