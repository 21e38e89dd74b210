"""Property tests over random valid inputs (issue 13, "Properties"): a scenario written by
scenario_to_yaml reads back as the same scenario (the same run, bit for bit), the same seed gives
the same bits and another seed other bits, and a trim flown without commands stays in its trim.
Each case draws from a seeded generator, so that a failure names a reproducible draw."""

from __future__ import annotations

import math
import random

import numpy as np
import pytest

import uavdyn

DRAWS = 12


def random_ball(rng: random.Random) -> dict:
    """A valid flat-Earth scenario with an inline vehicle and random numbers in their valid ranges."""
    # Principal moments that satisfy the triangle inequalities of a real body (each less than the
    # sum of the other two).
    a, b = rng.uniform(0.05, 1.0), rng.uniform(0.05, 1.0)
    c = rng.uniform(abs(a - b) + 0.01, a + b - 0.01)
    return {
        "vehicle": {
            "name": f"ball {rng.randrange(10**6)}",
            "mass_kg": rng.uniform(0.1, 50.0),
            "inertia_kgm2": {"Ixx": a, "Iyy": b, "Izz": c},
            "reference": {"area_m2": rng.uniform(0.01, 2.0), "span_m": rng.uniform(0.1, 5.0),
                          "chord_m": rng.uniform(0.05, 1.0)},
            "aerodynamics": {"model": "constant", "C_D": rng.uniform(0.0, 1.0)},
        },
        "earth": {"model": "flat"},
        "gravity": {"model": "constant", "g_mps2": rng.uniform(1.0, 20.0)},
        "atmosphere": {"model": "us1976"},
        "initial": {
            "position": {"north_m": rng.uniform(-1e4, 1e4), "east_m": rng.uniform(-1e4, 1e4),
                         "down_m": -rng.uniform(2000.0, 8000.0)},
            "velocity": {"ned_mps": [rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(-10, 10)]},
            "euler_deg": {"roll": rng.uniform(-180, 180), "pitch": rng.uniform(-89, 89), "yaw": rng.uniform(-180, 180)},
            "body_rates_dps": {"p": rng.uniform(-90, 90), "q": rng.uniform(-90, 90), "r": rng.uniform(-90, 90)},
        },
        "simulation": {"duration_s": rng.uniform(0.5, 3.0), "integrator": rng.choice(["rk4", "dp45"]),
                       "step_s": rng.choice([0.005, 0.01, 0.02])},
        "output": {"rate_hz": rng.choice([5, 10, 50])},
    }


@pytest.mark.parametrize("draw", range(DRAWS))
def test_a_scenario_written_as_yaml_reads_back_as_the_same_run(tmp_path, draw):
    d = random_ball(random.Random(draw))
    f = tmp_path / "s.yaml"
    f.write_text(uavdyn.scenario_to_yaml(d))
    from_file = uavdyn.simulate(uavdyn.load_scenario(f))
    from_dict = uavdyn.simulate(d)
    assert from_file.reason == from_dict.reason
    assert from_file.column_names == from_dict.column_names
    assert np.array_equal(from_file.data, from_dict.data), f"draw {draw}"


def turbulent_aerosonde(seed: int, duration_s: float) -> dict:
    return {
        "vehicle": "aerosonde",
        "earth": {"model": "flat"},
        "gravity": {"model": "constant", "g_mps2": 9.81},
        "atmosphere": {"model": "constant", "density_kgpm3": 1.2682},
        "turbulence": {"model": "dryden", "severity": "moderate"},
        "initial": {"trim": {"airspeed_mps": 25, "h_m": 300}},
        "simulation": {"duration_s": duration_s, "integrator": "rk4", "step_s": 0.01, "seed": seed},
        "output": {"rate_hz": 20},
    }


@pytest.mark.parametrize("draw", range(4))
def test_the_same_seed_gives_the_same_bits_and_another_seed_other_bits(draw):
    rng = random.Random(1000 + draw)
    seed, duration = rng.randrange(2**53), rng.uniform(1.0, 3.0)
    a = uavdyn.simulate(turbulent_aerosonde(seed, duration))
    b = uavdyn.simulate(turbulent_aerosonde(seed, duration))
    c = uavdyn.simulate(turbulent_aerosonde(seed + 1, duration))
    assert a.reason == "completed"
    assert np.array_equal(a.data, b.data)
    assert not np.array_equal(a["alpha_deg"], c["alpha_deg"])


@pytest.mark.parametrize("draw", range(DRAWS))
def test_a_trim_flown_without_commands_stays_in_trim(draw):
    """From the trim, with the commands held at the trim's, the flight repeats itself: after 5 s
    the airspeed and alpha are those of the trim. Tolerance: the trim's accelerations are below its
    tolerance of 1e-9 m/s^2 (and rad/s^2), which over 5 s move the airspeed by at most 5e-9 m/s and
    alpha by a like amount; the slowest unstable mode (the spiral, time to double over 10 s) adds
    less than a factor 2. 1e-6 m/s and 1e-6 deg leave room for the rounding of the trim's state."""
    rng = random.Random(2000 + draw)
    airspeed = rng.uniform(18.0, 32.0)
    gamma = rng.uniform(-3.0, 3.0)
    straight = rng.random() < 0.5
    spec = {"airspeed_mps": airspeed, "h_m": 500.0, "gamma_deg": gamma}
    if not straight:
        spec["radius_m"] = rng.choice([-1, 1]) * rng.uniform(200.0, 500.0)
    d = {
        "vehicle": "aerosonde",
        "earth": {"model": "flat"},
        "gravity": {"model": "constant", "g_mps2": 9.81},
        "atmosphere": {"model": "constant", "density_kgpm3": 1.2682},
        "initial": {"trim": spec},
        "simulation": {"duration_s": 5.0, "integrator": "rk4", "step_s": 0.01, "stop": {"at_ground": False}},
        "output": {"rate_hz": 10},
    }
    try:
        run = uavdyn.simulate(d)
    except uavdyn.ConfigError as e:  # a draw the airframe cannot trim: said in words, never flown
        assert "initial.trim: the trim did not converge" in str(e)
        return
    assert run.reason == "completed"
    va, alpha = run["airspeed_mps"], run["alpha_deg"]
    assert abs(va[-1] - airspeed) < 1e-6, f"draw {draw}: {va[0]} -> {va[-1]} m/s"
    assert abs(alpha[-1] - alpha[0]) < 1e-6, f"draw {draw}: alpha {alpha[0]} -> {alpha[-1]} deg"
    assert math.isfinite(float(run["h_m"][-1]))
