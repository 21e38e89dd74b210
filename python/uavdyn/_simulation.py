"""Simulation from Python: :func:`simulate` (a whole run, in C++, logged into one buffer that
becomes a NumPy array without a copy), :class:`Stepper` (one RK4 step per call, for loops closed
in Python), and :func:`read_csv_log` (the CSV of ``uavdyn sim`` as the same result object)."""

from __future__ import annotations

import errno
import os
from collections.abc import Callable, Iterator, Mapping
from typing import Any, Optional, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _uavdyn
from ._arrays import FloatArray, as_float, as_number
from ._scenario import scenario_from_dict

ScenarioLike = Union[_uavdyn.Scenario, str, "os.PathLike[str]", Mapping[str, Any]]
ControlsLike = Union[None, _uavdyn.Controls, Callable[[float], _uavdyn.Controls]]


def as_scenario(scenario: ScenarioLike) -> _uavdyn.Scenario:
    """A Scenario as is; a path is loaded (load_scenario); a dict is read (scenario_from_dict)."""
    if isinstance(scenario, _uavdyn.Scenario):
        return scenario
    if isinstance(scenario, (str, os.PathLike)):
        return _uavdyn.load_scenario(os.fspath(scenario))
    if isinstance(scenario, Mapping):
        return scenario_from_dict(scenario)
    raise TypeError(f"expected a Scenario, a scenario file or a scenario dict, got {type(scenario).__name__}")


class SimulationResult(Mapping[str, FloatArray]):
    """The log of a run and how it ended.

    A read-only mapping from the column names of ``uavdyn sim``'s CSV (time_s, lat_deg, ..., h_m,
    ..., wind_down_mps; uavdyn/sim/log_columns.hpp) to 1-D float64 arrays, one entry per sample:
    ``result["h_m"]``. The arrays are column views of one (samples, columns) array, ``data``.

    Attributes:
        data: the whole log, shape (samples, len(column_names)), float64.
        column_names: the column names in CSV order.
        reason: 'completed', 'ground', 'nonfinite', 'integrator_failure' or 'atmosphere_range'.
        message: one sentence on how the run ended, when, and which variable.
        t_end_s: time of the last state (s).
        steps: integration steps taken (None for a log read from a CSV file).
        samples: rows in the log.
    """

    __slots__ = ("data", "column_names", "reason", "message", "t_end_s", "steps", "samples", "_index")

    def __init__(self, data: FloatArray, column_names: list[str], reason: str, message: str,
                 t_end_s: float, steps: Optional[int]) -> None:
        data = np.asarray(data, dtype=np.float64)
        if data.ndim != 2 or data.shape[1] != len(column_names):
            raise ValueError(f"data has shape {data.shape}, expected (samples, {len(column_names)})")
        data.flags.writeable = False
        self.data = data
        self.column_names = tuple(column_names)
        self.reason = reason
        self.message = message
        self.t_end_s = float(t_end_s)
        self.steps = steps
        self.samples = int(data.shape[0])
        self._index = {name: i for i, name in enumerate(self.column_names)}

    @property
    def ok(self) -> bool:
        """True when the run completed or reached the ground (the CLI's exit status 0)."""
        return self.reason in ("completed", "ground")

    @property
    def columns(self) -> dict[str, FloatArray]:
        """A dict of every column (1-D read-only views, no copies)."""
        return {name: self.data[:, i] for name, i in self._index.items()}

    def __getitem__(self, name: str) -> FloatArray:
        try:
            return self.data[:, self._index[name]]
        except KeyError:
            raise KeyError(f"no column {name!r}; the columns are {', '.join(self.column_names)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self.column_names)

    def __len__(self) -> int:
        return len(self.column_names)

    def __repr__(self) -> str:
        return (f"SimulationResult(reason={self.reason!r}, samples={self.samples}, t_end_s={self.t_end_s}, "
                f"steps={self.steps}, message={self.message!r})")


def simulate(scenario: ScenarioLike, *, controls: ControlsLike = None) -> SimulationResult:
    """Flies a scenario from its initial state with its run settings (``scenario.simulation``:
    integrator rk4 or dp45, duration_s, step_s, output_interval_s, stop rules), exactly as
    ``uavdyn sim`` does, and returns the log as arrays.

    Args:
        scenario: a :class:`Scenario`, a scenario file path, or a scenario dict.
        controls: None (all zero), a :class:`Controls` held for the whole run, or a function
            ``controls(t_s) -> Controls`` called at the start of every integration step (with the
            GIL; slower, and for dp45 the step times are the integrator's).

    Returns:
        A :class:`SimulationResult` with the CSV's columns; its ``reason`` and ``message`` say how
        the run ended. A numerical outcome (ground, non-finite state, leaving the atmosphere) is
        not an exception.

    Raises:
        ConfigError: the scenario or its settings break a rule; controls (given, or returned by
            the function) with a command that is not finite or a throttle outside [0, 1].
        TypeError: controls that are not None, a Controls or a callable, or a function that
            returns something else.
    """
    sc = as_scenario(scenario)
    r = _uavdyn._simulate(sc, controls)
    return SimulationResult(r["data"], r["columns"], r["reason"], r["message"], r["t_end_s"], r["steps"])


class Stepper(_uavdyn.Stepper):
    """Fixed-step RK4 simulation of a scenario, advanced one step per call from Python
    (uavdyn::Stepper): set the controls, step, read the state and the air data.

    Each step is the RK4 step of :func:`simulate` with ``integrator: rk4`` (controls held over the
    step, quaternion renormalized after it), so the same steps give the same states bit for bit.
    The run stops like simulate's: ``ground`` (h below stop.min_h_m, located within the step),
    ``nonfinite`` or ``atmosphere_range``; there is no end time. After a stop, ``step()`` returns
    False and does nothing until ``reset()``.

    Args:
        scenario: a :class:`Scenario`, a scenario file path or a scenario dict.
        step_s: the RK4 step (s), in [1e-6, 10]; default ``scenario.simulation.step_s``.

    Controls (:meth:`set_controls`, ``controls = ...``) must be finite with the throttle in
    [0, 1] (the scenario reader's rule; ConfigError otherwise, the controls unchanged); a surface
    command beyond its actuator's limits is saturated there, as the scenario's own commands are,
    and ``flight_condition.deflections`` shows the effective value.

    Example::

        sim = uavdyn.Stepper("examples/nesc/atmos_01_dropped_sphere.yaml", step_s=0.01)
        while sim.t_s < 10.0 and sim.step():
            va = sim.air_data.airspeed_mps
            sim.set_controls(uavdyn.Controls(throttle=min(1.0, va / 100.0)))
    """

    __slots__ = ()

    def __init__(self, scenario: ScenarioLike, *, step_s: Optional[float] = None) -> None:
        super().__init__(as_scenario(scenario), step_s=None if step_s is None else as_number(step_s, "step_s"))

    def reset(self, state: Optional[ArrayLike] = None, *, t_s: float = 0.0) -> None:
        """Restarts at ``state`` ((n,) in the layout of ``state_names``; default the scenario's
        initial state) at time ``t_s`` (s); clears the stop and the recorded log; keeps the controls.

        Raises:
            ConfigError: a state of the wrong size, a NaN or infinite entry, an attitude
                quaternion that is not unit within 1e-6, or a t_s that is not finite or beyond
                1e9 s; the run goes on unchanged. (A state outside the atmosphere's range is
                accepted and stops the run at once, reason 'atmosphere_range'.)
            TypeError: a state or t_s that is not numeric (None inside the state, strings).
        """
        x = None if state is None else as_float(state, "state")
        super().reset(x, t_s=as_number(t_s, "t_s"))

    def log(self) -> SimulationResult:
        """The rows appended by :meth:`record` since the last reset, as a
        :class:`SimulationResult` (the columns of :func:`simulate`; ``reason`` is 'running' while
        the run goes on)."""
        data, names = self._log()
        reason = self.reason if self.reason is not None else "running"
        message = self.message or f"running at t = {self.t_s} s"
        return SimulationResult(data, names, reason, message, self.t_s, self.steps)


def read_csv_log(path: Union[str, "os.PathLike[str]"]) -> SimulationResult:
    """Reads a CSV log written by ``uavdyn sim`` (a header naming every column, one row per
    sample, a last line ``# status: REASON: MESSAGE``) into a :class:`SimulationResult`
    (``steps`` is None; ``t_end_s`` is the last time_s, NaN without rows or a time_s column).

    The C++ reader (uavdyn/io/csv_log_reader.hpp) is strict: it accepts what the log writer
    writes, numbers as it writes them (non-finite values only as ``nan``, ``-nan``, ``inf``,
    ``-inf``), and reads only regular files.

    Raises:
        FileNotFoundError: no such file.
        ValueError (ConfigError, 'path:line: reason'): no header, an empty or repeated column
            name, a row of the wrong width, a field that is not a number, no status line, a line
            after it; a path that is not a regular file or is too large.
    """
    p = os.fspath(path)
    if not os.path.exists(p):  # also a dangling link
        raise FileNotFoundError(errno.ENOENT, os.strerror(errno.ENOENT), p)
    names, data, reason, message = _uavdyn._read_csv_log(p)
    t_end = float(data[-1, names.index("time_s")]) if len(data) and "time_s" in names else float("nan")
    return SimulationResult(data, names, reason, message, t_end, None)
