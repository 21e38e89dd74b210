"""Frames over arrays: shapes, dtypes, broadcasting, errors, and agreement with the CLI's line
filters (geo2ecef, ecef2geo, geo2ned), which call the same C++ functions one point at a time and
print each number in its shortest round-trip form: the values must be equal bit for bit."""

from __future__ import annotations

import numpy as np
import pytest

import uavdyn
from conftest import run_cli

# Points over the whole range of the geodesy: equator, poles, the date line, below the ellipsoid,
# low orbit (heights -10 km to 1000 km, where ecef_to_geodetic is accurate to 1e-8 m).
LAT = np.array([0.0, 45.0, -33.8688, 89.999, -90.0, 90.0, 12.5, 60.0])
LON = np.array([0.0, 45.0, 151.2093, -179.5, 0.0, 10.0, 180.0, -75.25])
H = np.array([0.0, 10000.0, 58.0, -10000.0, 0.0, 1000.0, 1.0e6, 250.0])


def parse_lines(text: str) -> np.ndarray:
    return np.array([[float(v) for v in line.split()] for line in text.splitlines() if line.strip()])


def test_geodetic_to_ecef_shapes_and_dtypes():
    one = uavdyn.geodetic_to_ecef(45, 45, 10000)  # ints are converted
    assert one.shape == (3,) and one.dtype == np.float64
    many = uavdyn.geodetic_to_ecef(LAT, LON, H)
    assert many.shape == (LAT.size, 3) and many.dtype == np.float64
    assert np.array_equal(many[1], one)
    # Broadcasting: a 2 x 4 grid of latitudes and longitudes at one height.
    grid = uavdyn.geodetic_to_ecef(np.array([[10.0], [20.0]]), np.array([0.0, 1.0, 2.0, 3.0]), 500.0)
    assert grid.shape == (2, 4, 3)
    assert np.array_equal(grid[1, 2], uavdyn.geodetic_to_ecef(20.0, 2.0, 500.0))
    # float32 input gives float64 output.
    assert uavdyn.geodetic_to_ecef(np.float32(1.0), np.float32(2.0), np.float32(3.0)).dtype == np.float64
    assert uavdyn.geodetic_to_ecef([], [], []).shape == (0, 3)


def test_geodetic_to_ecef_rejects_a_latitude_out_of_range_naming_the_row():
    with pytest.raises(uavdyn.ConfigError, match=r"^lat_deg\[1\] = 95: must be in \[-90, 90\]$"):
        uavdyn.geodetic_to_ecef([10.0, 95.0], [0.0, 0.0], [0.0, 0.0])
    # NaN is an error, as in the CLI's geo2ecef (it used to pass through as NaN results).
    with pytest.raises(uavdyn.ConfigError, match=r"^lat_deg = nan: must be finite$"):
        uavdyn.geodetic_to_ecef(np.nan, 0.0, 0.0)


def test_shapes_that_do_not_broadcast_are_a_value_error():
    with pytest.raises(ValueError, match="cannot be broadcast"):
        uavdyn.geodetic_to_ecef([1.0, 2.0], [1.0, 2.0, 3.0], 0.0)
    with pytest.raises(ValueError, match=r"p_EoP_E_m must have shape \(\.\.\., 3\)"):
        uavdyn.ecef_to_geodetic(np.zeros((4, 2)))
    with pytest.raises(TypeError, match="lat_deg must be numeric"):
        uavdyn.geodetic_to_ecef("north", 0.0, 0.0)


def test_the_low_level_functions_want_rows_and_say_so():
    with pytest.raises(ValueError, match=r"lat_deg must have shape \(N,\), got \(2, 2\)"):
        uavdyn._uavdyn.geodetic_to_ecef(np.zeros((2, 2)), np.zeros(4), np.zeros(4))
    with pytest.raises(ValueError, match="lon_deg has 3 rows, lat_deg has 2"):
        uavdyn._uavdyn.geodetic_to_ecef(np.zeros(2), np.zeros(3), np.zeros(2))


def test_geodetic_to_ecef_equals_the_cli(cli):
    text = "".join(f"{a!r} {b!r} {c!r}\n" for a, b, c in zip(LAT, LON, H))
    r = run_cli(cli, "geo2ecef", stdin=text)
    assert r.returncode == 0, r.stderr
    assert np.array_equal(parse_lines(r.stdout), uavdyn.geodetic_to_ecef(LAT, LON, H))


def test_ecef_to_geodetic_equals_the_cli(cli):
    p = uavdyn.geodetic_to_ecef(LAT, LON, H) + np.array([0.25, -0.5, 0.125])
    r = run_cli(cli, "ecef2geo", stdin="".join(f"{x!r} {y!r} {z!r}\n" for x, y, z in p))
    assert r.returncode == 0, r.stderr
    lat, lon, h = uavdyn.ecef_to_geodetic(p)
    assert lat.shape == lon.shape == h.shape == (LAT.size,)
    assert np.array_equal(parse_lines(r.stdout), np.stack([lat, lon, h], axis=-1))


def test_geodetic_to_ned_equals_the_cli(cli):
    origin = dict(origin_lat_deg=36.5, origin_lon_deg=-121.8, origin_h_m=12.0)
    lat = np.array([36.6, 36.5, 36.4, 37.0])
    lon = np.array([-121.9, -121.8, -121.7, -122.5])
    h = np.array([100.0, 12.0, -5.0, 3000.0])
    r = run_cli(cli, "geo2ned", "--origin", "36.5", "-121.8", "12", stdin="".join(
        f"{a!r} {b!r} {c!r}\n" for a, b, c in zip(lat, lon, h)))
    assert r.returncode == 0, r.stderr
    ned = uavdyn.geodetic_to_ned(lat, lon, h, **origin)
    assert ned.shape == (4, 3)
    assert np.array_equal(parse_lines(r.stdout), ned)
    assert np.array_equal(ned[1], np.zeros(3))  # the origin itself


def test_round_trips_recover_the_points():
    lat, lon, h = uavdyn.ecef_to_geodetic(uavdyn.geodetic_to_ecef(LAT, LON, H))
    # Documented accuracy of calc_geodetic: 1e-8 m and 1e-12 deg. Longitude is undefined at the
    # poles (returned as 0) and 180 deg comes back as 180 or -180.
    off_pole = np.abs(LAT) < 90.0
    assert np.allclose(lat, LAT, rtol=0, atol=1e-12)
    assert np.allclose(np.mod(lon[off_pole] - LON[off_pole] + 180.0, 360.0) - 180.0, 0.0, atol=1e-12)
    assert np.allclose(h, H, rtol=0, atol=1e-8)
    origin = dict(origin_lat_deg=-45.0, origin_lon_deg=170.0, origin_h_m=-20.0)
    p = np.array([[1000.0, -2000.0, 50.0], [0.0, 0.0, 0.0], [-30e3, 40e3, -5e3]])
    lat2, lon2, h2 = uavdyn.ned_to_geodetic(p, **origin)
    assert np.allclose(uavdyn.geodetic_to_ned(lat2, lon2, h2, **origin), p, rtol=0, atol=1e-8)


def test_a_single_point_gives_scalars():
    lat, lon, h = uavdyn.ecef_to_geodetic([6378137.0, 0.0, 0.0])
    assert np.ndim(lat) == 0 and isinstance(lat, float)
    assert (lat, lon, h) == (0.0, 0.0, 0.0)


def test_ned_origin_is_checked():
    with pytest.raises(uavdyn.ConfigError, match=r"^origin_lat_deg = 91: must be finite and in \[-90, 90\]$"):
        uavdyn.geodetic_to_ned(0.0, 0.0, 0.0, origin_lat_deg=91.0, origin_lon_deg=0.0, origin_h_m=0.0)
    with pytest.raises(TypeError):
        uavdyn.geodetic_to_ned(0.0, 0.0, 0.0, 1.0, 2.0, 3.0)  # the origin is keyword-only


def test_wind_triangle_shapes_and_the_three_attitude_forms():
    n = 5
    yaw = np.linspace(-3.0, 3.0, n)
    pitch = np.full(n, 0.1)
    v_g = np.column_stack([20.0 * np.cos(yaw), 20.0 * np.sin(yaw), np.full(n, -1.0)])
    wind = np.array([3.0, -4.0, 0.5])  # one wind for all rows: broadcast
    by_euler = uavdyn.wind_triangle(v_g, wind, pitch_rad=pitch, yaw_rad=yaw)
    by_q = uavdyn.wind_triangle(v_g, wind, q_NB=uavdyn.euler_to_quaternion(0.0, pitch, yaw))
    by_R = uavdyn.wind_triangle(v_g, wind, R_NB=uavdyn.euler_to_dcm(0.0, pitch, yaw))
    assert set(by_euler) == {"v_AB_B_mps", "airspeed_mps", "alpha_rad", "beta_rad", "ground_speed_mps",
                             "course_rad", "gamma_rad", "gamma_a_rad", "heading_rad", "crab_rad"}
    assert by_euler["v_AB_B_mps"].shape == (n, 3)
    for k, v in by_euler.items():
        assert v.dtype == np.float64
        if k != "v_AB_B_mps":
            assert v.shape == (n,)
        assert np.allclose(v, by_q[k], rtol=0, atol=1e-12) and np.array_equal(v, by_R[k]), k
    # V_a = |v_g - wind| whatever the attitude.
    assert np.allclose(by_euler["airspeed_mps"], np.linalg.norm(v_g - wind, axis=-1), rtol=1e-15)
    assert np.allclose(by_euler["heading_rad"], yaw, atol=1e-15)


def test_wind_triangle_needs_exactly_one_attitude_form():
    with pytest.raises(TypeError, match="exactly one form"):
        uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0])
    with pytest.raises(TypeError, match=r"exactly one form.*\(got 2\)"):
        uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 0.0, 0.0], yaw_rad=0.0, q_NB=[1.0, 0.0, 0.0, 0.0])
    one = uavdyn.wind_triangle([10.0, 0.0, 0.0], [0.0, 5.0, 0.0], yaw_rad=0.0)
    assert isinstance(one["airspeed_mps"], float) and one["v_AB_B_mps"].shape == (3,)
    assert one["airspeed_mps"] == pytest.approx(np.hypot(10.0, 5.0), rel=1e-15)
