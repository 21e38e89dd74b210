"""Rotations over NumPy arrays: aerospace 3-2-1 Euler angles (rad), Hamilton unit quaternions q_NB
scalar first (qw, qx, qy, qz), and direction cosine matrices R_NB (v_N = R_NB v_B). The loops run
in C++ (uavdyn._uavdyn, over uavdyn/math); this layer broadcasts and restores shapes.

Euler angles: R_NB = Rz(yaw) Ry(pitch) Rx(roll) (active form). Results have roll and yaw in
(-pi, pi], pitch in [-pi/2, pi/2]. At gimbal lock (|cos pitch| < 1e-9, pitch within about 6e-8 deg
of +-90 deg) only yaw - roll (pitch = +90 deg) or yaw + roll (pitch = -90 deg) is defined: roll is
returned as 0 and yaw carries the whole rotation about the vertical, so that the angles reproduce
the rotation.

Inputs are checked (ConfigError, a ValueError, naming the argument, the row, the value and the
rule): angles must be finite and pitch in [-pi/2, pi/2] (as the scenario reader's
``euler_deg.pitch`` in [-90, 90]; a pitch beyond it is most often degrees given as radians);
quaternions must be unit within 1e-6 (they are then normalized; a zero, non-finite or scaled
quaternion is an error, e.g. ``q_NB = [0, 0, 0, 0]: must be a unit quaternion, | |q| - 1 | <= 1e-06
(norm 0)``); DCMs must be finite, orthonormal within 1e-6 (max |R^T R - I|) and proper (det +1).
None, booleans and strings are a TypeError.
"""

from __future__ import annotations

from numpy.typing import ArrayLike

from . import _uavdyn
from ._arrays import FloatArray, broadcast_scalars, rows, shaped


def euler_to_quaternion(roll_rad: ArrayLike, pitch_rad: ArrayLike, yaw_rad: ArrayLike) -> FloatArray:
    """q_NB, scalar first with qw >= 0, of 3-2-1 Euler angles (rad) broadcast to a shape S.

    Returns an array of shape S + (4,): q = qz(yaw) qy(pitch) qx(roll) (uavdyn::calc_q_from_euler).
    """
    shape, (r, p, y) = broadcast_scalars(roll_rad=roll_rad, pitch_rad=pitch_rad, yaw_rad=yaw_rad)
    return _uavdyn.euler_to_quaternion(r, p, y).reshape(shape + (4,))


def quaternion_to_euler(q_NB: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """3-2-1 Euler angles (roll_rad, pitch_rad, yaw_rad), each of shape S, of quaternions q_NB of
    shape S + (4,), scalar first, unit within 1e-6 (normalized first), with the gimbal-lock rule of the module
    docstring (uavdyn::calc_euler_from_q)."""
    shape, q = rows(q_NB, "q_NB", (4,))
    r, p, y = _uavdyn.quaternion_to_euler(q)
    return shaped(r, shape), shaped(p, shape), shaped(y, shape)


def euler_to_dcm(roll_rad: ArrayLike, pitch_rad: ArrayLike, yaw_rad: ArrayLike) -> FloatArray:
    """R_NB = Rz(yaw) Ry(pitch) Rx(roll), shape S + (3, 3), of 3-2-1 Euler angles (rad) broadcast
    to a shape S (uavdyn::calc_R_NB_from_euler)."""
    shape, (r, p, y) = broadcast_scalars(roll_rad=roll_rad, pitch_rad=pitch_rad, yaw_rad=yaw_rad)
    return _uavdyn.euler_to_dcm(r, p, y).reshape(shape + (3, 3))


def quaternion_to_dcm(q_NB: ArrayLike) -> FloatArray:
    """R_NB, shape S + (3, 3), of quaternions q_NB of shape S + (4,), scalar first, unit within
    1e-6, normalized first: R = I + 2 qw S(qv) + 2 S(qv)^2 (uavdyn::calc_R_from_q)."""
    shape, q = rows(q_NB, "q_NB", (4,))
    return _uavdyn.quaternion_to_dcm(q).reshape(shape + (3, 3))


def dcm_to_quaternion(R_NB: ArrayLike) -> FloatArray:
    """q_NB, scalar first with qw >= 0, shape S + (4,), of rotation matrices R_NB of shape
    S + (3, 3), by Shepperd's method (uavdyn::calc_q_from_R)."""
    shape, R = rows(R_NB, "R_NB", (3, 3))
    return _uavdyn.dcm_to_quaternion(R).reshape(shape + (4,))


def dcm_to_euler(R_NB: ArrayLike) -> tuple[FloatArray, FloatArray, FloatArray]:
    """3-2-1 Euler angles (roll_rad, pitch_rad, yaw_rad), each of shape S, of R_NB of shape
    S + (3, 3), with the gimbal-lock rule of the module docstring (uavdyn::calc_euler_from_R_NB)."""
    shape, R = rows(R_NB, "R_NB", (3, 3))
    r, p, y = _uavdyn.dcm_to_euler(R)
    return shaped(r, shape), shaped(p, shape), shaped(y, shape)
