"""Shape handling shared by the vectorized functions: inputs are broadcast against each other,
flattened to N rows for the C++ loops, and the results are given back the broadcast shape.
A single point (scalar inputs) gives NumPy scalars or arrays of the trailing shape only.

Inputs are numbers only: None, booleans, strings, complex numbers and objects are a TypeError
naming the argument (NumPy would turn None into NaN and "1.5" into 1.5 without a word); values
(NaN, ranges, unit quaternions) are checked in C++ (python/bind_*.cpp)."""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]


def _short(value: Any) -> str:
    """``repr(value)``, cut after 60 characters for a message."""
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _is_real(x: Any) -> bool:
    return isinstance(x, numbers.Real) and not isinstance(x, (bool, np.bool_))


def as_float(value: ArrayLike, name: str) -> FloatArray:
    """``value`` as a float64 array.

    Raises:
        TypeError: naming ``name``, when it is None or holds anything but real numbers (None,
            booleans, strings, complex numbers, objects).
        ValueError: a ragged nesting of lists (no rectangular shape).
    """
    if value is None:
        raise TypeError(f"{name} must be numeric (float64), got None")
    try:
        a = np.asarray(value)
    except ValueError as e:  # ragged lists
        raise ValueError(f"{name} must be a rectangular array of numbers: {e}") from None
    kind = a.dtype.kind
    if kind == "O":
        for x in a.reshape(-1):
            if not _is_real(x):
                raise TypeError(f"{name} must be numeric (float64), got {_short(value)} (holding {x!r})")
    elif kind not in "fiu":
        raise TypeError(f"{name} must be numeric (float64), got {_short(value)} (dtype {a.dtype})")
    return np.asarray(a, dtype=np.float64)


def as_number(value: Any, name: str) -> float:
    """``value`` (a real number: int, float or a NumPy scalar or 0-d array) as a float.

    Raises:
        TypeError: naming ``name``, for None, a boolean, a string, a complex number, an object or an
            array of more than one value. NaN and infinities pass; the C++ side checks the range.
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if not _is_real(value):
        raise TypeError(f"{name} must be a real number, got {_short(value)}")
    return float(value)


def as_int(value: Any, name: str) -> int:
    """``value`` (an int, a NumPy integer, or a float with an integral value) as an int.

    Raises:
        TypeError: naming ``name``, for None, a boolean, a string or another object.
        ValueError: a float that is not a finite whole number (2.5, NaN, inf).
    """
    if isinstance(value, np.ndarray) and value.ndim == 0:
        value = value[()]
    if isinstance(value, numbers.Integral) and not isinstance(value, (bool, np.bool_)):
        return int(value)
    if _is_real(value):
        f = float(value)
        if f.is_integer():
            return int(f)
        raise ValueError(f"{name} = {f}: must be a whole number")
    raise TypeError(f"{name} must be an integer, got {_short(value)}")


def broadcast_scalars(**named: ArrayLike) -> tuple[tuple[int, ...], list[FloatArray]]:
    """Broadcasts same-unit scalar fields (e.g. lat_deg, lon_deg, h_m) to one shape S and returns
    S and the flattened, contiguous (N,) arrays."""
    arrays = [as_float(v, k) for k, v in named.items()]
    try:
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
    except ValueError:
        shapes = ", ".join(f"{k} {a.shape}" for k, a in zip(named, arrays))
        raise ValueError(f"the shapes cannot be broadcast together: {shapes}") from None
    flat = [np.ascontiguousarray(np.broadcast_to(a, shape)).reshape(-1) for a in arrays]
    return shape, flat


def rows(value: ArrayLike, name: str, tail: tuple[int, ...]) -> tuple[tuple[int, ...], FloatArray]:
    """Splits an array of shape S + tail into S and its (N,) + tail rows."""
    a = as_float(value, name)
    if a.ndim < len(tail) or a.shape[a.ndim - len(tail):] != tail:
        want = ", ".join(["..."] + [str(t) for t in tail])
        raise ValueError(f"{name} must have shape ({want}), got {a.shape}")
    lead = a.shape[: a.ndim - len(tail)]
    return lead, np.ascontiguousarray(a).reshape((-1,) + tail)


def shaped(a: FloatArray, shape: tuple[int, ...]) -> Any:
    """``a`` with leading shape ``shape``: a NumPy scalar for a 0-d result."""
    return a.reshape(shape + a.shape[1:])[()]
