"""The package surface: what is exported, docstrings with units, the type stubs, py.typed, and
the exception type."""

from __future__ import annotations

import ast
import inspect
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

import uavdyn
from uavdyn import _uavdyn


def test_the_module_is_the_compiled_extension():
    assert _uavdyn.__name__ == "uavdyn._uavdyn"
    assert Path(_uavdyn.__file__).suffix == ".so"


@pytest.mark.skipif(not sys.platform.startswith("linux") or shutil.which("nm") is None, reason="needs ELF and nm")
def test_the_extension_exports_only_its_init_function():
    # The library inside the module is linked with its symbols hidden (-Wl,--exclude-libs,ALL):
    # exported, each of its functions could be interposed, and the link-time optimizer could not
    # inline one into another (the BatchStepper's step was 25 % slower than in C++).
    out = subprocess.run(["nm", "-D", "--defined-only", _uavdyn.__file__], capture_output=True, text=True, check=True)
    functions = [line.split()[-1] for line in out.stdout.splitlines() if line.split()[1:2] == ["T"]]
    assert functions == ["PyInit__uavdyn"]


def test_every_public_name_exists_and_has_a_docstring():
    for name in uavdyn.__all__:
        obj = getattr(uavdyn, name)
        assert (obj.__doc__ or "").strip(), f"uavdyn.{name} has no docstring"


def test_docstrings_of_the_array_functions_name_their_units():
    for name, units in {
        "geodetic_to_ecef": ["(deg)", "(m)"],
        "ecef_to_geodetic": ["deg", "(m)"],
        "geodetic_to_ned": ["(deg, deg, m)"],
        "wind_triangle": ["(m/s)"],
        "euler_to_quaternion": ["(rad)", "scalar first"],
        "quaternion_to_euler": ["scalar first"],
        "simulate": ["Controls"],
    }.items():
        doc = getattr(uavdyn, name).__doc__
        for u in units:
            assert u in doc, f"uavdyn.{name}'s docstring does not mention {u!r}"


def test_keywords_carry_their_units():
    # Keyword names follow the C++ names with a unit suffix (CONVENTIONS: Units).
    for fn in (uavdyn.geodetic_to_ecef, uavdyn.geodetic_to_ned, uavdyn.euler_to_quaternion, uavdyn.euler_to_dcm,
               uavdyn.wind_triangle):
        for p in inspect.signature(fn).parameters.values():
            assert p.name.endswith(("_deg", "_m", "_rad", "_mps")) or p.name in ("q_NB", "R_NB"), (fn, p.name)


def test_the_stub_declares_every_public_attribute_of_the_extension():
    stub = Path(_uavdyn.__file__).with_name("_uavdyn.pyi")
    assert stub.is_file()
    assert (stub.parent / "py.typed").is_file()
    tree = ast.parse(stub.read_text())
    declared = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    public = {n for n in dir(_uavdyn) if not n.startswith("__")}
    assert public - declared == set(), f"missing from _uavdyn.pyi: {sorted(public - declared)}"


def test_config_error_is_a_value_error():
    assert issubclass(uavdyn.ConfigError, ValueError)
    assert "file and line" in uavdyn.ConfigError.__doc__
