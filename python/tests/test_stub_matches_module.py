"""The type stubs python/uavdyn/_uavdyn.pyi against the built module uavdyn._uavdyn: every
function and class of the module is declared, with the same parameter names (and the same
keyword-only ones) as pybind11's signatures; every method, property and attribute of each class
is declared, as a property when read-only and as an attribute or property when writable; and
nothing declared is missing from the module. The checker itself is tested on stubs with a
misnamed keyword, a missing function and a declaration the module lacks, so that it can fail."""

from __future__ import annotations

import ast
import re
from pathlib import Path
from types import ModuleType
from typing import Optional, Union

import pytest

from conftest import ROOT
from uavdyn import _uavdyn

STUB = ROOT / "python" / "uavdyn" / "_uavdyn.pyi"

# Dunders that a class must declare in the stub when the module's class defines them itself
# (pybind11 adds others, such as __repr__ and __hash__, that typing does not need).
DECLARED_DUNDERS = {"__init__", "__call__", "__getattr__", "__copy__", "__deepcopy__", "__eq__", "__len__",
                    "__getitem__", "__iter__", "__enter__", "__exit__"}


# ---- the module's side: pybind11's signature lines ----------------------------------------------

def _split_top_level(text: str) -> list[str]:
    """``text`` split at the commas outside brackets, angle brackets and quotes."""
    parts, depth, quote, current = [], 0, "", []
    for c in text:
        if quote:
            quote = "" if c == quote else quote
        elif c in "'\"":
            quote = c
        elif c in "([{<":
            depth += 1
        elif c in ")]}>":
            depth -= 1
        elif c == "," and depth == 0:
            parts.append("".join(current).strip())
            current = []
            continue
        current.append(c)
    if "".join(current).strip():
        parts.append("".join(current).strip())
    return parts


def module_parameters(func: object, name: str) -> Optional[tuple[list[str], list[str]]]:
    """(positional-or-keyword names, keyword-only names) of a pybind11 function or method, read
    from the first line of its docstring ("name(a: int, *, b: float = 0.0) -> None"); ``self``
    left out. None for an overloaded function (no single signature)."""
    doc = (getattr(func, "__doc__", None) or "").lstrip()
    first = doc.splitlines()[0] if doc else ""
    if first.startswith("Overloaded function"):
        return None
    match = re.match(rf"{re.escape(name)}\((.*)\)\s*->", first)
    assert match, f"{name}: no pybind11 signature line in its docstring: {first!r}"
    positional: list[str] = []
    keyword: list[str] = []
    target = positional
    for part in _split_top_level(match.group(1)):
        pname = part.split(":", 1)[0].split("=", 1)[0].strip()
        if pname == "*":
            target = keyword
        elif pname not in ("self", "/"):
            target.append(pname.lstrip("*"))
    return positional, keyword


# ---- the stub's side ------------------------------------------------------------------------

def stub_parameters(node: Union[ast.FunctionDef, ast.AsyncFunctionDef], method: bool) -> tuple[list[str], list[str]]:
    args = [a.arg for a in node.args.posonlyargs + node.args.args]
    if method and not any(isinstance(d, ast.Name) and d.id == "staticmethod" for d in node.decorator_list):
        args = args[1:]  # self
    return args, [a.arg for a in node.args.kwonlyargs]


def _decorators(node: ast.AST) -> set[str]:
    names = set()
    for d in getattr(node, "decorator_list", []):
        if isinstance(d, ast.Name):
            names.add(d.id)
        elif isinstance(d, ast.Attribute):
            names.add(d.attr)
    return names


class StubClass:
    def __init__(self, node: ast.ClassDef):
        self.methods: dict[str, ast.FunctionDef] = {}
        self.properties: set[str] = set()
        self.setters: set[str] = set()
        self.attributes: set[str] = set()
        for item in node.body:
            if isinstance(item, ast.FunctionDef):
                decorators = _decorators(item)
                if "property" in decorators:
                    self.properties.add(item.name)
                elif "setter" in decorators:
                    self.setters.add(item.name)
                else:
                    self.methods[item.name] = item
            elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                self.attributes.add(item.target.id)

    def names(self) -> set[str]:
        return set(self.methods) | self.properties | self.attributes


def stub_problems(stub_source: str, module: ModuleType) -> list[str]:
    """Every difference between the stub and the module, one line each (empty when they agree)."""
    tree = ast.parse(stub_source)
    functions: dict[str, ast.FunctionDef] = {}
    classes: dict[str, StubClass] = {}
    variables: set[str] = set()
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            functions[node.name] = node
        elif isinstance(node, ast.ClassDef):
            classes[node.name] = StubClass(node)
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            variables.add(node.target.id)
    problems: list[str] = []

    def compare(where: str, func: object, name: str, stub: ast.FunctionDef, method: bool) -> None:
        got = module_parameters(func, name)
        if got is None:
            return
        want = stub_parameters(stub, method)
        # pybind11 names an argument without py::arg "arg0", "arg1", ...: positional only, its
        # name is not part of the interface, so any name in the stub will do.
        got = ([w if re.fullmatch(r"arg\d+", g) and i < len(want[0]) else g for i, (g, w) in
                enumerate(zip(got[0], want[0] + [""] * len(got[0])))], got[1])
        if got != want:
            problems.append(f"{where}: the module has parameters {got[0]} and keyword-only {got[1]}, "
                            f"the stub {want[0]} and keyword-only {want[1]}")

    module_names = {n for n in dir(module) if not n.startswith("__")}
    for name in sorted(module_names):
        obj = getattr(module, name)
        if isinstance(obj, type):
            if name not in classes:
                problems.append(f"class {name}: in the module, not in the stub")
                continue
            problems += class_problems(name, obj, classes[name], compare)
        elif callable(obj):
            if name not in functions:
                problems.append(f"function {name}: in the module, not in the stub")
                continue
            compare(f"function {name}", obj, name, functions[name], method=False)
        elif name not in variables:
            problems.append(f"{name}: in the module, not in the stub")
    for name in sorted(set(functions) | set(classes) | variables):
        if name not in module_names:
            problems.append(f"{name}: in the stub, not in the module")
    return problems


def class_problems(name: str, cls: type, stub: StubClass, compare) -> list[str]:
    problems: list[str] = []
    own = vars(cls)
    if issubclass(cls, BaseException):
        return problems  # ConfigError: registered by pybind11, its members are Python's
    for member, value in own.items():
        where = f"{name}.{member}"
        if member.startswith("__") and member not in DECLARED_DUNDERS:
            continue
        if type(value).__name__ == "wrapper_descriptor":
            continue  # a slot pybind11 fills itself (__init__ of a class without py::init: no constructor)
        if member.startswith("__") and member == "__init__" and "__init__" not in stub.methods:
            problems.append(f"{where}: in the module, not in the stub")
            continue
        if isinstance(value, property):
            if member not in stub.names():
                problems.append(f"{where}: a property in the module, not in the stub")
            elif value.fset is None and member in stub.attributes:
                problems.append(f"{where}: read-only in the module, a writable attribute in the stub")
            elif value.fset is not None and member in stub.properties and member not in stub.setters:
                problems.append(f"{where}: writable in the module, a read-only property in the stub")
            continue
        func = value.__func__ if isinstance(value, staticmethod) else value
        if not callable(func):
            continue
        if member not in stub.methods:
            problems.append(f"{where}: a method in the module, not in the stub")
            continue
        is_static = isinstance(value, staticmethod)
        if is_static != ("staticmethod" in _decorators(stub.methods[member])):
            problems.append(f"{where}: static in one of the module and the stub only")
        compare(where, getattr(cls, member), member, stub.methods[member], method=True)
    for member in sorted(stub.names()):
        if not hasattr(cls, member):
            problems.append(f"{name}.{member}: in the stub, not in the module")
    return problems


# ---- the tests --------------------------------------------------------------------------------

def test_the_stub_declares_the_module_exactly():
    problems = stub_problems(STUB.read_text(), _uavdyn)
    assert not problems, "python/uavdyn/_uavdyn.pyi differs from the module:\n" + "\n".join(problems)


def _mutated(old: str, new: str) -> str:
    text = STUB.read_text()
    assert old in text, old
    return text.replace(old, new, 1)


@pytest.mark.parametrize("old, new, expected", [
    # a misnamed keyword (the old spelling of _trim's height)
    ("radius_m: float, h_m: float,", "radius_m: float, altitude_m: float,", "function _trim: the module has parameters"),
    # a keyword that became positional
    ("def calc_derivative(self, state: ArrayLike, controls: Controls, *, t_s: float = 0.0)",
     "def calc_derivative(self, state: ArrayLike, controls: Controls, t_s: float = 0.0)",
     "Model.calc_derivative: the module has parameters"),
    # a function left out
    ("def linear_input_names() -> list[str]: ...\n", "", "function linear_input_names: in the module, not in the stub"),
    # a property left out
    ("    @property\n    def yaw_rad(self) -> float: ...\n", "",
     "TrimResult.yaw_rad: a property in the module, not in the stub"),
    # a declaration the module does not have (an old property name)
    ("    def roll_rad(self) -> float: ...", "    def phi_rad(self) -> float: ...",
     "TrimResult.phi_rad: in the stub, not in the module"),
])
def test_the_check_catches_a_difference(old, new, expected):
    problems = stub_problems(_mutated(old, new), _uavdyn)
    assert any(expected in p for p in problems), problems


def test_a_misnamed_keyword_is_found_in_the_signature_line():
    params = module_parameters(_uavdyn._trim, "_trim")
    assert params is not None and "h_m" in params[1] and "yaw_deg" in params[1] and params[0] == ["model"]
