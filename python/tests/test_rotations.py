"""Rotations over arrays: shapes, the scalar-first order, round trips and gimbal lock."""

from __future__ import annotations

import math

import numpy as np
import pytest

import uavdyn

rng = np.random.default_rng(20240601)
N = 1000
ROLL = rng.uniform(-math.pi, math.pi, N)
PITCH = rng.uniform(-math.pi / 2 + 1e-3, math.pi / 2 - 1e-3, N)
YAW = rng.uniform(-math.pi, math.pi, N)


def test_quaternions_are_scalar_first():
    q = uavdyn.euler_to_quaternion(0.0, 0.0, math.pi / 2)  # 90 deg about z
    assert q.shape == (4,)
    assert np.allclose(q, [math.cos(math.pi / 4), 0.0, 0.0, math.sin(math.pi / 4)], atol=1e-16)


def test_shapes_of_every_conversion():
    q = uavdyn.euler_to_quaternion(ROLL, PITCH, YAW)
    R = uavdyn.euler_to_dcm(ROLL, PITCH, YAW)
    assert q.shape == (N, 4) and R.shape == (N, 3, 3) and q.dtype == R.dtype == np.float64
    assert uavdyn.quaternion_to_dcm(q).shape == (N, 3, 3)
    assert uavdyn.dcm_to_quaternion(R).shape == (N, 4)
    for angles in (uavdyn.quaternion_to_euler(q), uavdyn.dcm_to_euler(R)):
        assert len(angles) == 3 and all(a.shape == (N,) for a in angles)
    assert uavdyn.euler_to_dcm(np.zeros((2, 3)), 0.0, 0.0).shape == (2, 3, 3, 3)
    with pytest.raises(ValueError, match=r"q_NB must have shape \(\.\.\., 4\)"):
        uavdyn.quaternion_to_euler(np.zeros((5, 3)))


def test_dcms_are_rotations_and_map_body_x_to_the_heading():
    R = uavdyn.euler_to_dcm(ROLL, PITCH, YAW)
    eye = np.broadcast_to(np.eye(3), R.shape)
    assert np.allclose(np.einsum("nji,njk->nik", R, R), eye, atol=1e-14)
    assert np.allclose(np.linalg.det(R), 1.0, atol=1e-14)
    # v_N = R_NB v_B: the body x axis points along (cos yaw cos pitch, sin yaw cos pitch, -sin pitch).
    x_N = R[:, :, 0]
    assert np.allclose(x_N, np.column_stack([np.cos(YAW) * np.cos(PITCH), np.sin(YAW) * np.cos(PITCH),
                                             -np.sin(PITCH)]), atol=1e-14)


def test_round_trips():
    q = uavdyn.euler_to_quaternion(ROLL, PITCH, YAW)
    assert np.all(q[:, 0] >= 0.0)
    roll, pitch, yaw = uavdyn.quaternion_to_euler(q)
    assert np.allclose(roll, ROLL, atol=1e-9) and np.allclose(pitch, PITCH, atol=1e-9)
    assert np.allclose(yaw, YAW, atol=1e-9)
    assert np.allclose(uavdyn.quaternion_to_dcm(q), uavdyn.euler_to_dcm(ROLL, PITCH, YAW), atol=1e-15)
    assert np.allclose(uavdyn.dcm_to_quaternion(uavdyn.quaternion_to_dcm(q)), q, atol=1e-15)
    # A quaternion within 1e-6 of unit norm is normalized first; one further off is an error
    # (tests/test_hostile_inputs.py), not silently normalized.
    assert np.allclose(uavdyn.quaternion_to_dcm((1.0 + 1e-7) * q), uavdyn.quaternion_to_dcm(q), atol=1e-15)
    with pytest.raises(uavdyn.ConfigError, match=r"must be a unit quaternion.*\(norm 3[.0-9]*\)"):
        uavdyn.quaternion_to_dcm(3.0 * q)


def test_gimbal_lock_puts_the_whole_vertical_rotation_in_yaw():
    # pitch = +90 deg: only yaw - roll is defined; roll comes back 0, yaw = yaw - roll.
    roll, pitch, yaw = uavdyn.quaternion_to_euler(uavdyn.euler_to_quaternion(0.3, math.pi / 2, 0.5))
    assert roll == 0.0
    assert pitch == pytest.approx(math.pi / 2, abs=1e-8)
    assert yaw == pytest.approx(0.2, abs=1e-8)
    # pitch = -90 deg: yaw + roll.
    roll, pitch, yaw = uavdyn.dcm_to_euler(uavdyn.euler_to_dcm(0.3, -math.pi / 2, 0.5))
    assert roll == 0.0 and yaw == pytest.approx(0.8, abs=1e-8)
