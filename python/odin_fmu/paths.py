"""Where the package finds the FMUs and, in a source checkout, how it builds them.

The FMU directory is, first match wins:

1. an explicit directory (`dist_dir(path)`, the CLI's `--dist`);
2. the environment variable `ODIN_DIST`;
3. `dist/` of the repository this package sits in (an editable install from a checkout:
   `python/odin_fmu/` two levels below the root that holds `Cargo.toml` and `fmu-build/`);
4. `dist/` of the current directory.

    from odin_fmu import paths
    paths.dist_dir()                 # Path of the FMU directory (see above)
    paths.fmu_paths()                # (OdinAuv.fmu, RegionTrackingController.fmu) there
    paths.guidance_path()            # OdinGuidance.fmu there (the third FMU: the reference)
    paths.build_fmus()               # cargo run -p fmu-build, if stale (checkout only)

`build_fmus` only ever builds into the repository's own `dist/`, and never with `ODIN_NO_BUILD`
set (the tests set it: scripts/test builds before pytest); FMUs named by `ODIN_DIST` or an
explicit directory are never rebuilt, and outside a checkout missing FMUs are an error that
says where they were looked for.
"""

from __future__ import annotations

import fcntl
import os
import subprocess
from pathlib import Path

# The command that builds and packages the FMUs into the checkout's dist/ (run in its root).
BUILD_COMMAND = ["cargo", "run", "--locked", "-p", "fmu-build"]

PLANT_NAME = "OdinAuv.fmu"
CTRL_NAME = "RegionTrackingController.fmu"
GUIDANCE_NAME = "OdinGuidance.fmu"


def repo_root() -> Path | None:
    """The source checkout this package is installed from (editable install), else None."""
    root = Path(__file__).resolve().parents[2]
    if (root / "Cargo.toml").is_file() and (root / "fmu-build").is_dir():
        return root
    return None


def results_dir() -> Path:
    """Default output directory: `results/` of the checkout, else of the current directory."""
    return (repo_root() or Path.cwd()) / "results"


def dist_dir(dist=None) -> Path:
    """The FMU directory: `dist` if given, else `ODIN_DIST`, else the checkout's `dist/`, else
    `./dist` (see the module doc). The directory need not exist yet (`build_fmus` makes it)."""
    if dist is not None:
        return Path(dist)
    env = os.environ.get("ODIN_DIST")
    if env:
        return Path(env)
    root = repo_root()
    if root is not None:
        return root / "dist"
    return Path.cwd() / "dist"


def fmu_paths(dist=None) -> tuple[Path, Path]:
    """(plant, controller) FMU paths in `dist_dir(dist)` (not checked)."""
    d = dist_dir(dist)
    return d / PLANT_NAME, d / CTRL_NAME


def guidance_path(dist=None) -> Path:
    """The guidance FMU in `dist_dir(dist)`, raising FileNotFoundError if it is not there."""
    g = dist_dir(dist) / GUIDANCE_NAME
    if not g.is_file():
        how = (
            f"build it with `{' '.join(BUILD_COMMAND)}`"
            if _is_repo_dist(g.parent)
            else "point ODIN_DIST or --dist at a directory holding it"
        )
        raise FileNotFoundError(f"no {GUIDANCE_NAME} in {g.parent} ({_source(dist)}); {how}")
    return g


def require_fmus(dist=None) -> tuple[Path, Path]:
    """`fmu_paths(dist)`, raising FileNotFoundError that says where they were looked for."""
    plant, ctrl = fmu_paths(dist)
    missing = [p for p in (plant, ctrl) if not p.is_file()]
    if missing:
        how = (
            f"build them with `{' '.join(BUILD_COMMAND)}`"
            if _is_repo_dist(plant.parent)
            else "point ODIN_DIST or --dist at a directory holding both"
        )
        raise FileNotFoundError(
            f"no {', '.join(p.name for p in missing)} in {plant.parent} ({_source(dist)}); {how}"
        )
    return plant, ctrl


def _source(dist) -> str:
    if dist is not None:
        return "given explicitly"
    if os.environ.get("ODIN_DIST"):
        return "from ODIN_DIST"
    return "the checkout's dist/" if repo_root() is not None else "./dist: no checkout, no ODIN_DIST"


def _is_repo_dist(d: Path) -> bool:
    root = repo_root()
    return root is not None and Path(d).resolve() == (root / "dist").resolve()


def fmu_sources(root: Path | None = None) -> list[Path]:
    """The files the FMUs are built from (for the staleness check)."""
    root = root or repo_root()
    if root is None:
        return []
    files = [root / n for n in ("Cargo.toml", "Cargo.lock", "build.rs")]
    for d in ("src", "fmu-build", "modelDescription"):
        files += [p for p in (root / d).rglob("*") if p.is_file() and "target" not in p.parts]
    return [p for p in files if p.exists()]


def fmus_stale(dist=None) -> bool:
    """True if an FMU is missing or (in the checkout's own dist/) older than a source; the
    guidance FMU counts in the checkout's dist/ only (fmu-build writes all three)."""
    fmus = fmu_paths(dist)
    if _is_repo_dist(fmus[0].parent):
        fmus = (*fmus, fmus[0].parent / GUIDANCE_NAME)
    if not all(p.exists() for p in fmus):
        return True
    if not _is_repo_dist(fmus[0].parent):
        return False  # someone else's FMUs (ODIN_DIST, --dist): never rebuild them
    built = min(p.stat().st_mtime for p in fmus)
    return any(p.stat().st_mtime > built for p in fmu_sources())


def build_fmus(force: bool = False, quiet: bool = False, dist=None) -> tuple[Path, Path]:
    """Run `cargo run -p fmu-build` in the checkout when its dist/ is missing or
    stale (or `force`); returns the FMU paths. FMUs elsewhere are checked, never built."""
    plant, ctrl = fmu_paths(dist)
    if not (force or fmus_stale(dist)):
        return plant, ctrl
    if not _is_repo_dist(plant.parent):
        return require_fmus(dist)
    if os.environ.get("ODIN_NO_BUILD"):
        # The tests (python/tests/conftest.py) set it: they use what scripts/test built, never cargo.
        raise FileNotFoundError(
            f"the FMUs in {plant.parent} are missing or older than the sources, "
            f"and ODIN_NO_BUILD is set: build them with `{' '.join(BUILD_COMMAND)}`"
        )
    # One build at a time (pytest-xdist workers, two commands at once): the others wait on the
    # lock, then find the FMUs fresh.
    lock = repo_root() / "target" / "build-fmus.lock"
    lock.parent.mkdir(exist_ok=True)
    with open(lock, "w") as f:
        fcntl.flock(f, fcntl.LOCK_EX)
        if force or fmus_stale(dist):
            cmd = BUILD_COMMAND + (["-q"] if quiet else [])
            subprocess.run(cmd, cwd=repo_root(), check=True, stdout=subprocess.DEVNULL if quiet else None)
    return require_fmus(dist)
