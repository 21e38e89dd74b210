"""Shared fixtures of the Python tests: the source tree, the `uavdyn` CLI of the same build, the
book's Aerosonde model and its trim, and a guard that the run collected tests (so that pytest's
exit code 5, "no tests collected", cannot pass for a result in CTest)."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(os.environ.get("UAVDYN_SOURCE_DIR", Path(__file__).resolve().parents[2]))
NESC = ROOT / "examples" / "nesc"


def _cli_path() -> Path:
    env = os.environ.get("UAVDYN_CLI")
    return Path(env) if env else ROOT / "build" / "release" / "bin" / "uavdyn"


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def cli() -> Path:
    """The uavdyn CLI built with the module (CTest passes its path in UAVDYN_CLI)."""
    path = _cli_path()
    if not path.is_file():
        pytest.fail(f"the uavdyn CLI is not at {path}: build it, or set UAVDYN_CLI")
    return path


def run_cli(cli: Path, *args: str, stdin: str = "") -> subprocess.CompletedProcess[str]:
    return subprocess.run([str(cli), *args], input=stdin, capture_output=True, text=True, timeout=120)


def run_python(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess[str]:
    """Runs `python3 args...` with this interpreter and the same uavdyn on the path."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(p for p in sys.path if p)
    env["MPLBACKEND"] = "Agg"
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=300, env=env,
                          cwd=str(cwd) if cwd else None)


def pytest_collection_finish(session: pytest.Session) -> None:
    if not session.items and not session.config.option.collectonly:
        raise pytest.UsageError("no Python tests were collected from python/tests: check the path")


@pytest.fixture(scope="module")
def model() -> "uavdyn.Model":
    """The Aerosonde in Beard & McLain's constant air (1.2682 kg/m^3) and gravity (9.81 m/s^2)."""
    import uavdyn

    return uavdyn.Model.from_airframe("aerosonde", density_kgpm3=1.2682, gravity_mps2=9.81)


@pytest.fixture(scope="module")
def trimmed(model) -> "uavdyn.TrimResult":
    """That model's straight, level trim at 25 m/s."""
    import uavdyn

    return uavdyn.trim(model, airspeed_mps=25.0)
