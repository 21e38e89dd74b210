"""Frames over NumPy arrays: WGS-84 geodetic <-> ECEF (frame E), geodetic <-> local NED (frame N
at an origin No), and the wind triangle. The loops run in C++ (uavdyn._uavdyn); this layer
broadcasts the inputs and restores their shape.

Geodetic positions are three same-shape arrays (``lat_deg``, ``lon_deg``, ``h_m``: deg, deg, m
above the WGS-84 ellipsoid), so that each carries its unit; Cartesian positions are arrays of shape
(..., 3) (m). Frames and names: docs/notation.md.
"""

from __future__ import annotations

from typing import Optional

import numpy as np
from numpy.typing import ArrayLike

from . import _uavdyn
from ._arrays import FloatArray, as_float, as_number, broadcast_scalars, rows, shaped
from ._rotations import euler_to_dcm, quaternion_to_dcm


def _origin(lat_deg: float, lon_deg: float, h_m: float) -> dict[str, float]:
    """The NED origin's keyword arguments as floats; TypeError naming the one that is not a number."""
    return {"origin_lat_deg": as_number(lat_deg, "origin_lat_deg"),
            "origin_lon_deg": as_number(lon_deg, "origin_lon_deg"), "origin_h_m": as_number(h_m, "origin_h_m")}


def geodetic_to_ecef(lat_deg: ArrayLike, lon_deg: ArrayLike, h_m: ArrayLike) -> FloatArray:
    """ECEF positions p_EoP_E (m) of WGS-84 geodetic positions.

    Args:
        lat_deg: geodetic latitude (deg), in [-90, 90].
        lon_deg: longitude (deg).
        h_m: height above the ellipsoid (m).
        The three broadcast against each other to a shape S.

    Returns:
        Array of shape S + (3,): x, y, z in E (m); (3,) for one point.

    Raises:
        ConfigError: (a ValueError) NaN or inf, a latitude outside [-90, 90], a longitude outside
            [-540, 540] or a height outside [-10000, 1000000] m (the range where the conversions
            are accurate; the rules of ``uavdyn geo2ecef``), naming the argument and the row.
        TypeError: None or a value that is not a number.

    x = (N + h) cos(lat) cos(lon), y = (N + h) cos(lat) sin(lon), z = (N (1 - e^2) + h) sin(lat),
    N = a / sqrt(1 - e^2 sin^2(lat)) (uavdyn::calc_p_EoP_E; the CLI's ``uavdyn geo2ecef``).
    """
    shape, (lat, lon, h) = broadcast_scalars(lat_deg=lat_deg, lon_deg=lon_deg, h_m=h_m)
    return _uavdyn.geodetic_to_ecef(lat, lon, h).reshape(shape + (3,))


def ecef_to_geodetic(p_EoP_E_m: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """WGS-84 geodetic coordinates of ECEF positions.

    Args:
        p_EoP_E_m: ECEF positions (m), shape S + (3,).

    Returns:
        (lat_deg, lon_deg, h_m), each of shape S (NumPy scalars for one point): latitude in
        [-90, 90] deg, longitude in (-180, 180] deg, height above the ellipsoid (m). Accurate to
        1e-8 m and 1e-12 deg for heights from -10 km to 1000 km (Bowring's method run twice;
        uavdyn::calc_geodetic; the CLI's ``uavdyn ecef2geo``).

    Raises:
        ConfigError: NaN or inf, or a position whose height is outside [-10000, 1000000] m (the
            Earth's centre, say), where the result would not be accurate (``uavdyn ecef2geo``'s
            rule).
        TypeError: None or a value that is not a number.
    """
    shape, p = rows(p_EoP_E_m, "p_EoP_E_m", (3,))
    lat, lon, h = _uavdyn.ecef_to_geodetic(p)
    return shaped(lat, shape), shaped(lon, shape), shaped(h, shape)


def geodetic_to_ned(
    lat_deg: ArrayLike,
    lon_deg: ArrayLike,
    h_m: ArrayLike,
    *,
    origin_lat_deg: float,
    origin_lon_deg: float,
    origin_h_m: float,
) -> FloatArray:
    """Positions in the local NED frame N at the origin No of geodetic positions.

    Args:
        lat_deg, lon_deg, h_m: geodetic positions (deg, deg, m), broadcast to a shape S.
        origin_lat_deg, origin_lon_deg, origin_h_m: the origin No (deg, deg, m).

    Returns:
        p_NoP_N (m), shape S + (3,): north, east, down in the plane tangent to the ellipsoid at No
        (down along the ellipsoid normal at No) (uavdyn::LocalNed; ``uavdyn geo2ned``).

    Raises:
        ConfigError: a position or an origin outside the ranges of :func:`geodetic_to_ecef`, NaN
            or inf (``uavdyn geo2ned``'s rules).
        TypeError: None or a value that is not a number.
    """
    shape, (lat, lon, h) = broadcast_scalars(lat_deg=lat_deg, lon_deg=lon_deg, h_m=h_m)
    p = _uavdyn.geodetic_to_ned(lat, lon, h, **_origin(origin_lat_deg, origin_lon_deg, origin_h_m))
    return p.reshape(shape + (3,))


def ned_to_geodetic(
    p_NoP_N_m: ArrayLike, *, origin_lat_deg: float, origin_lon_deg: float, origin_h_m: float
) -> tuple[FloatArray, FloatArray, FloatArray]:
    """Geodetic coordinates of positions in the local NED frame at the origin No.

    Args:
        p_NoP_N_m: north, east, down from No (m), shape S + (3,).
        origin_lat_deg, origin_lon_deg, origin_h_m: the origin No (deg, deg, m).

    Returns:
        (lat_deg, lon_deg, h_m), each of shape S (uavdyn::LocalNed; ``uavdyn ned2geo``).

    Raises:
        ConfigError: an origin outside the ranges of :func:`geodetic_to_ecef`, NaN or inf, or a
            result outside the height range (``uavdyn ned2geo``'s rules).
        TypeError: None or a value that is not a number.
    """
    shape, p = rows(p_NoP_N_m, "p_NoP_N_m", (3,))
    lat, lon, h = _uavdyn.ned_to_geodetic(p, **_origin(origin_lat_deg, origin_lon_deg, origin_h_m))
    return shaped(lat, shape), shaped(lon, shape), shaped(h, shape)


def wind_triangle(
    v_NB_N_mps: ArrayLike,
    v_NA_N_mps: ArrayLike,
    *,
    roll_rad: Optional[ArrayLike] = None,
    pitch_rad: Optional[ArrayLike] = None,
    yaw_rad: Optional[ArrayLike] = None,
    q_NB: Optional[ArrayLike] = None,
    R_NB: Optional[ArrayLike] = None,
) -> dict[str, FloatArray]:
    """Air data and flight-path angles of the wind triangle V_a = V_g - V_w.

    Args:
        v_NB_N_mps: ground velocity of B, in the local NED (m/s), shape S1 + (3,).
        v_NA_N_mps: wind, the velocity of the air mass, in NED (m/s), shape S2 + (3,).
        The attitude of B in N, in exactly one form: 3-2-1 Euler angles ``roll_rad``,
        ``pitch_rad``, ``yaw_rad`` (rad; an angle left out is 0), or the quaternion ``q_NB``
        (..., 4) scalar first, or the DCM ``R_NB`` (..., 3, 3).
        All leading shapes broadcast to one shape S.

    Returns:
        A dict of arrays of shape S (S + (3,) for the vector): ``v_AB_B_mps`` (air-relative
        velocity in B, m/s), ``airspeed_mps``, ``alpha_rad`` = atan2(w_r, u_r), ``beta_rad`` =
        asin(v_r / V_a) (both 0 at V_a = 0), ``ground_speed_mps``, ``course_rad`` (chi of the
        ground velocity), ``gamma_rad`` (inertial flight-path angle), ``gamma_a_rad`` (air-mass
        flight-path angle), ``heading_rad`` (psi), ``crab_rad`` (chi - psi in (-pi, pi])
        (uavdyn::calc_wind_triangle).

    Raises:
        TypeError: no attitude, or more than one form of it; None or a value that is not a number.
        ConfigError: a velocity that is not finite, an attitude that is not a rotation: Euler
            angles not finite or a pitch outside [-pi/2, pi/2], a quaternion not unit within 1e-6,
            a DCM not orthonormal within 1e-6 or improper (det -1).
    """
    euler_given = any(a is not None for a in (roll_rad, pitch_rad, yaw_rad))
    forms = sum([euler_given, q_NB is not None, R_NB is not None])
    if forms != 1:
        raise TypeError(
            "give the attitude in exactly one form: roll_rad/pitch_rad/yaw_rad, q_NB or R_NB"
            + (f" (got {forms})" if forms else ""))
    if euler_given:
        R = euler_to_dcm(0.0 if roll_rad is None else roll_rad, 0.0 if pitch_rad is None else pitch_rad,
                         0.0 if yaw_rad is None else yaw_rad)
    elif q_NB is not None:
        R = quaternion_to_dcm(q_NB)
    else:
        R = as_float(R_NB, "R_NB")
    vg = as_float(v_NB_N_mps, "v_NB_N_mps")
    vw = as_float(v_NA_N_mps, "v_NA_N_mps")
    for name, a, tail in (("v_NB_N_mps", vg, (3,)), ("v_NA_N_mps", vw, (3,)), ("R_NB", R, (3, 3))):
        if a.ndim < len(tail) or a.shape[a.ndim - len(tail):] != tail:
            want = ", ".join(["..."] + [str(t) for t in tail])
            raise ValueError(f"{name} must have shape ({want}), got {a.shape}")
    try:
        shape = np.broadcast_shapes(vg.shape[:-1], vw.shape[:-1], R.shape[:-2])
    except ValueError:
        raise ValueError(
            f"the shapes cannot be broadcast together: v_NB_N_mps {vg.shape}, v_NA_N_mps {vw.shape}, "
            f"attitude {R.shape}") from None

    def flat(a: FloatArray, tail: tuple[int, ...]) -> FloatArray:
        return np.ascontiguousarray(np.broadcast_to(a, shape + tail)).reshape((-1,) + tail)

    out = _uavdyn.wind_triangle(flat(vg, (3,)), flat(vw, (3,)), flat(R, (3, 3)))
    return {k: shaped(v, shape) for k, v in out.items()}
