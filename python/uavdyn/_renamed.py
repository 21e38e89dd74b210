"""Old keyword spellings refused with the new one (uavdyn/core/renamed_name.hpp: altitude -> h,
heading -> yaw, phi/theta/psi -> roll/pitch/yaw), as the CLI refuses its old options."""

from __future__ import annotations

import functools
import inspect
from typing import Any, Callable, TypeVar

from . import _uavdyn

F = TypeVar("F", bound=Callable[..., Any])


def refuse_renamed(func: F) -> F:
    """``func`` with a TypeError that names the new spelling for an old keyword:
    ``trim() got an unexpected keyword argument 'altitude_m' (renamed: use 'h_m')``. The
    signature (inspect.signature) stays the function's own."""
    names = list(inspect.signature(func).parameters)

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        for key in kwargs:
            if key not in names:
                new = _uavdyn._renamed_name(key, names)
                if new is not None:
                    raise TypeError(f"{func.__name__}() got an unexpected keyword argument {key!r} (renamed: use {new!r})")
        return func(*args, **kwargs)

    return wrapper  # type: ignore[return-value]
