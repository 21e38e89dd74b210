"""Trim, linearization and modes (uavdyn/analysis/*.hpp) with keyword arguments: the same flight
condition, trim variables and environment options as ``uavdyn trim`` and ``uavdyn linearize``,
and results with the same names as their ``--json`` output."""

from __future__ import annotations

import math
import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Optional, Union

import numpy as np
from numpy.typing import ArrayLike

from . import _uavdyn
from ._arrays import as_float, as_int, as_number
from ._renamed import refuse_renamed
from ._uavdyn import LinearModel, Mode, Model, TransferFunctionCoefficients, TrimResult

#: What trim() and linearize() accept as the model: a Model, a Scenario (its model), or an
#: airframe (a bundled airframe's name or a vehicle file, in Model.from_airframe's default
#: environment).
ModelLike = Union[Model, _uavdyn.Scenario, str, "os.PathLike[str]"]


def as_model(model: ModelLike) -> Model:
    """``model`` as a :class:`Model`: a Model as it is, a Scenario's model
    (:meth:`Model.from_scenario`), or an airframe name or file in the default environment of
    :meth:`Model.from_airframe` (US 1976 atmosphere, WGS-84 normal gravity, flat Earth, calm)."""
    if isinstance(model, Model):
        return model
    if isinstance(model, _uavdyn.Scenario):
        return Model.from_scenario(model)
    if isinstance(model, (str, os.PathLike)):
        return Model.from_airframe(os.fspath(model))
    raise TypeError(f"model must be a uavdyn.Model, a Scenario or an airframe name or file, got {type(model).__name__}")


def _free_list(free: Union[None, str, Iterable[str], Mapping[str, Optional[float]]]) -> list[tuple[str, Optional[float]]]:
    if free is None:
        return []
    if isinstance(free, str):
        return [(free, None)]
    if isinstance(free, Mapping):
        return [(str(k), None if v is None else as_number(v, f"free[{k!r}]")) for k, v in free.items()]
    return [(str(k), None) for k in free]


@refuse_renamed
def trim(
    model: ModelLike,
    *,
    airspeed_mps: float = 25.0,
    gamma_deg: float = 0.0,
    radius_m: float = math.inf,
    h_m: float = 100.0,
    yaw_deg: float = 0.0,
    hold: str = "auto",
    fix: Optional[Mapping[str, float]] = None,
    free: Union[None, str, Iterable[str], Mapping[str, Optional[float]]] = None,
    tolerance: float = 1e-9,
    max_iterations: int = 200,
) -> TrimResult:
    """Trims ``model`` in steady flight (Beard & McLain's trim, solved by Levenberg-Marquardt),
    as ``uavdyn trim`` does with the same options.

    Args:
        model: a :class:`Model`, a :class:`Scenario`, or an airframe ("aerosonde", "zagi", a
            vehicle file) in the default environment; use :meth:`Model.from_airframe` for a
            constant density or gravity, a wind, or the WGS-84 Earth.
        airspeed_mps: airspeed Va relative to the air mass (m/s).
        gamma_deg: air-mass-relative flight-path angle, climbing > 0 (deg).
        radius_m: turn radius (m): > 0 right, < 0 left, ``math.inf`` straight.
        h_m: height h above the ellipsoid (m).
        yaw_deg: yaw (the Euler angle of R_NB) relative to north (deg).
        hold: "auto" (wings level when straight, coordinated, beta = 0, in a turn), "roll" (bank
            held, sideslip free) or "sideslip" (sideslip held, bank free).
        fix: custom trim: variables held at a value, e.g. ``{"throttle": 0.6, "elevator_deg": -5}``.
            Names: airspeed_mps, gamma_deg, alpha_deg, beta_deg, roll_deg, elevator_deg,
            aileron_deg, rudder_deg, throttle (0..1), flaps_deg; an angle may also be given in rad
            (``gamma_rad``).
        free: custom trim: variables solved for, a name, a list of names or a dict of names to
            initial guesses (None: the current value), e.g. ``["gamma_deg"]``. Exactly 6
            variables must end up free (by default alpha, the free one of roll and sideslip,
            elevator, aileron, rudder and throttle).
        tolerance: the largest residual must fall below it (m/s^2, rad/s^2), in (0, 1].
        max_iterations: Levenberg-Marquardt iterations at most, in [1, 10^6].

    Returns:
        a :class:`TrimResult`. A trim that does not work out is not an exception: ``converged``
        is False and ``message`` says why.

    Raises:
        ConfigError: a malformed trim: an unknown variable name, not exactly 6 free variables, a
            non-finite value, airspeed <= 0, radius 0 or NaN, a bad ``hold``, a tolerance outside
            (0, 1], max_iterations outside [1, 10^6].
        TypeError: None, a boolean or a string where a number is due (naming the argument); an old
            keyword (``altitude_m``, ``heading_deg``), naming the new one.
    """
    if fix is not None and not isinstance(fix, Mapping):
        raise TypeError(f"fix must be a dict of trim variable names to values, got {type(fix).__name__}")
    if not isinstance(hold, str):
        raise TypeError(f"hold must be 'auto', 'roll' or 'sideslip', got {hold!r}")
    fix_list = [(str(k), as_number(v, f"fix[{k!r}]")) for k, v in (fix or {}).items()]
    return _uavdyn._trim(as_model(model), airspeed_mps=as_number(airspeed_mps, "airspeed_mps"),
                         gamma_deg=as_number(gamma_deg, "gamma_deg"), radius_m=as_number(radius_m, "radius_m"),
                         h_m=as_number(h_m, "h_m"), yaw_deg=as_number(yaw_deg, "yaw_deg"), hold=hold, fix=fix_list,
                         free=_free_list(free), tolerance=as_number(tolerance, "tolerance"),
                         max_iterations=_iterations(max_iterations))


def _iterations(value: Any) -> int:
    n = as_int(value, "max_iterations")
    if not 1 <= n <= 1_000_000:
        raise _uavdyn.ConfigError(f"max_iterations = {n}: must be in [1, 1000000]")
    return n


@refuse_renamed
def linearize(
    at: Union[TrimResult, ModelLike],
    state: Optional[ArrayLike] = None,
    controls: Optional[_uavdyn.Controls] = None,
    *,
    form: str = "quaternion",
    outputs: Sequence[str] = (),
) -> LinearModel:
    """The linear model x_dot = A dx + B du, y = C dx + D du by central differences
    (uavdyn::linearize), at a trim or at any state.

    Args:
        at: a :class:`TrimResult` (linearized at its state and controls, with its model), or a
            model (as for :func:`trim`) with ``state`` and ``controls``.
        state: the state, (n,) in the layout of ``Model.state_names`` (SI, quaternion scalar
            first); only with a model.
        controls: the commands (:class:`Controls`: rad, throttle 0..1); only with a model.
        form: "quaternion" (the model's own state; A has one extra eigenvalue along q, the norm
            correction) or "euler" (north_m ... down_m, u_mps ... w_mps, roll_rad, pitch_rad,
            yaw_rad, p_radps ... r_radps, extra states), which :func:`longitudinal` and
            :func:`lateral` need.
        outputs: names for C and D: airspeed_mps, alpha_rad, beta_rad, gamma_rad, course_rad,
            h_m, roll_rad, pitch_rad, yaw_rad, p_radps, q_radps, r_radps, or a state name.

    Raises:
        ConfigError: an unknown form or output; a state of the wrong size, with a NaN or infinite
            entry or an attitude quaternion that is not unit within 1e-6; controls that are not
            finite or a throttle outside [0, 1].
        TypeError: a state that is not numeric (None, strings), controls that are not Controls.
    """
    if isinstance(at, TrimResult):
        if state is not None or controls is not None:
            raise TypeError("linearize(trim) takes no state or controls: they are the trim's")
        model, x, u = at.model, at.state, at.controls
    else:
        if state is None or controls is None:
            raise TypeError("linearize(model, state, controls): give the state and the controls (or a TrimResult)")
        if not isinstance(controls, _uavdyn.Controls):
            raise TypeError(f"controls must be a uavdyn.Controls, got {type(controls).__name__}")
        model, x, u = as_model(at), as_float(state, "state"), controls
    if isinstance(outputs, str):
        outputs = [outputs]
    return _uavdyn._linearize(model, x, u, form=form, outputs=list(outputs))


@dataclass(frozen=True)
class LinearAnalysis:
    """The linear analysis of a trim, the fields of ``uavdyn linearize --json``: the trim, the
    full models (quaternion and Euler forms), the decoupled longitudinal and lateral-directional
    models, their modes (longitudinal first) and the transfer-function coefficients."""

    trim: TrimResult
    full: LinearModel
    full_euler: LinearModel
    longitudinal: LinearModel
    lateral: LinearModel
    modes: list[Mode] = field(default_factory=list)
    transfer_functions: Optional[TransferFunctionCoefficients] = None

    def mode(self, name: str) -> Mode:
        """The first mode named ``name`` ("short_period", "phugoid", "dutch_roll", ...); KeyError
        listing the names when there is none."""
        for m in self.modes:
            if m.name == name:
                return m
        raise KeyError(f"no mode named {name!r} (modes: {', '.join(m.name for m in self.modes)})")

    def to_dict(self) -> dict[str, Any]:
        """The analysis as ``uavdyn linearize --json`` writes it (matrices as lists of rows): the
        same record (uavdyn/analysis/records.hpp), converted by the same function as every
        to_dict()."""
        if self.transfer_functions is None:
            raise ValueError("LinearAnalysis.to_dict: no transfer_functions (make it with linear_analysis)")
        return _uavdyn._linear_analysis_dict(self.trim, self.full, self.full_euler, self.longitudinal, self.lateral,
                                             self.modes, self.transfer_functions)


def linear_analysis(trim: TrimResult) -> LinearAnalysis:
    """What ``uavdyn linearize`` computes at a trim: :func:`linearize` in both forms,
    :func:`longitudinal` and :func:`lateral` of the Euler form, their modes
    (:func:`calc_longitudinal_modes` then :func:`calc_lateral_modes`) and
    :func:`calc_transfer_function_coefficients`.

    Raises:
        ValueError: the trim did not converge (there is nothing to linearize about), with its
            message, as ``uavdyn linearize`` fails.
    """
    if not isinstance(trim, TrimResult):
        raise TypeError(f"linear_analysis takes a TrimResult (from uavdyn.trim), got {type(trim).__name__}")
    if not trim.converged:
        raise ValueError(f"the trim did not converge, nothing to linearize about: {trim.message}")
    full = linearize(trim)
    euler = linearize(trim, form="euler")
    lon = _uavdyn.longitudinal(euler)
    lat = _uavdyn.lateral(euler)
    modes = list(_uavdyn.calc_longitudinal_modes(lon)) + list(_uavdyn.calc_lateral_modes(lat))
    return LinearAnalysis(trim=trim, full=full, full_euler=euler, longitudinal=lon, lateral=lat, modes=modes,
                          transfer_functions=_uavdyn.calc_transfer_function_coefficients(trim))
