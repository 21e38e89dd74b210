"""The setuptools build of the Python package uavdyn (pyproject.toml; pip install ., pip wheel .).

The build step drives the CMake project: it configures a Release build of its own under
build/temp.* (tests, benchmarks and the built-in data dirs off) and builds the targets
_uavdyn (the extension) and uavdyn_cli, or, when the environment variable UAVDYN_CMAKE_BUILD_DIR
names an existing build dir with both built (CTest's packaging tests: the release build), takes
them from there. The wheel holds:
  uavdyn/*.py, _uavdyn.pyi, py.typed   python/uavdyn/
  uavdyn/_version.py                   the project version of CMakeLists.txt, the one place it is set
  uavdyn/_uavdyn.<EXT_SUFFIX>          the extension
  uavdyn/_bin/uavdyn                   the C++ CLI, run by the console script `uavdyn` (_cli.py)
  uavdyn/data/airframes/*.yaml         the bundled airframes (UAVDYN_DATA_DIR, set by __init__.py)
  uavdyn/data/verify/...               the data of `uavdyn verify` (cmake/uavdyn_verify_data.txt)
Extra CMake arguments: UAVDYN_CMAKE_ARGS (split on spaces), e.g. "-DUAVDYN_WITH_MPI=OFF".
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import sysconfig
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent


def project_version() -> str:
    """The version in project(uavdyn VERSION x.y.z) of the top CMakeLists.txt."""
    m = re.search(r"project\(\s*uavdyn\s+VERSION\s+(\d+\.\d+\.\d+)\b", (ROOT / "CMakeLists.txt").read_text())
    if m is None:
        raise RuntimeError("CMakeLists.txt: no 'project(uavdyn VERSION x.y.z' to take the version from")
    return m.group(1)


VERSION = project_version()


def verify_data_files() -> list[tuple[Path, str]]:
    """The files of `uavdyn verify` and their folders under data/verify, by the list that the CMake
    install reads too (cmake/uavdyn_verify_data.txt: a glob relative to the root, then the folder)."""
    files = []
    for line in (ROOT / "cmake" / "uavdyn_verify_data.txt").read_text().splitlines():
        if not line.strip() or line.startswith("#"):
            continue
        pattern, folder = line.split()
        matched = sorted(ROOT.glob(pattern))
        if not matched:
            raise RuntimeError(f"cmake/uavdyn_verify_data.txt: '{pattern}' matches no file")
        files += [(f, folder) for f in matched]
    return files


class BuildPy(build_py):
    """The pure-Python files, plus the generated _version.py, the airframes and the verify data as package data."""

    def run(self) -> None:
        super().run()
        package = Path(self.build_lib) / "uavdyn"
        (package / "_version.py").write_text(
            f'# Generated from the project version (CMakeLists.txt); do not edit.\n__version__ = "{VERSION}"\n')
        airframes = package / "data" / "airframes"
        shutil.rmtree(airframes, ignore_errors=True)
        airframes.mkdir(parents=True)
        for f in sorted((ROOT / "data" / "airframes").glob("*.yaml")):
            shutil.copy2(f, airframes / f.name)
        verify = package / "data" / "verify"
        shutil.rmtree(verify, ignore_errors=True)
        for f, folder in verify_data_files():
            (verify / folder).mkdir(parents=True, exist_ok=True)
            shutil.copy2(f, verify / folder / f.name)


class BuildWithCMake(build_ext):
    """The extension and the CLI from a CMake build (this one's, or UAVDYN_CMAKE_BUILD_DIR)."""

    def build_extension(self, ext: Extension) -> None:
        given = os.environ.get("UAVDYN_CMAKE_BUILD_DIR")
        build_dir = Path(given).resolve() if given else self._cmake_build()
        suffix = sysconfig.get_config_var("EXT_SUFFIX")
        module = build_dir / "python" / "uavdyn" / f"_uavdyn{suffix}"
        cli = build_dir / "bin" / "uavdyn"
        for f, target in ((module, "_uavdyn"), (cli, "uavdyn_cli")):
            if not f.is_file():
                raise RuntimeError(f"{f} is missing: build the target {target} in {build_dir} "
                                   f"(with -DUAVDYN_BUILD_PYTHON=ON and this Python, {sys.executable})")
        dest = Path(self.get_ext_fullpath(ext.name))
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(module, dest)
        (dest.parent / "_bin").mkdir(exist_ok=True)
        shutil.copy2(cli, dest.parent / "_bin" / "uavdyn")

    def _cmake_build(self) -> Path:
        build_dir = Path(self.build_temp).resolve()
        configure = ["cmake", "-S", str(ROOT), "-B", str(build_dir), "-DCMAKE_BUILD_TYPE=Release",
                     "-DUAVDYN_BUILD_TESTS=OFF", "-DUAVDYN_BUILD_BENCHMARKS=OFF", "-DUAVDYN_BUILD_PYTHON=ON",
                     "-DUAVDYN_BUILTIN_DATA_DIRS=OFF", f"-DPython3_EXECUTABLE={sys.executable}",
                     *os.environ.get("UAVDYN_CMAKE_ARGS", "").split()]
        if shutil.which("ninja") and not (build_dir / "CMakeCache.txt").exists():
            configure += ["-G", "Ninja"]
        subprocess.run(configure, check=True)
        subprocess.run(["cmake", "--build", str(build_dir), "--target", "_uavdyn", "uavdyn_cli"], check=True)
        return build_dir


# egg-info goes under build/ rather than into the source tree.
(ROOT / "build").mkdir(exist_ok=True)
setup(
    version=VERSION,
    packages=["uavdyn"],
    package_dir={"uavdyn": "python/uavdyn"},
    package_data={"uavdyn": ["py.typed", "*.pyi"]},
    ext_modules=[Extension("uavdyn._uavdyn", sources=[])],
    cmdclass={"build_py": BuildPy, "build_ext": BuildWithCMake},
    options={"egg_info": {"egg_base": "build"}},
    zip_safe=False,
)
