"""uavdyn.monte_carlo(trajectories=...): the saved trajectories returned as the arrays and
attributes of the HDF5 file that `uavdyn mc --trajectories` writes for the same ensemble (read
with h5py), bit for bit; True gives the CLI's default columns; a run's samples are those of its
own turbulent drop (time on the output grid, h_m falling); bad values are ConfigErrors naming the
key."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import uavdyn
from conftest import run_cli

# A turbulent dispersed drop (the Dryden gusts make every run's samples its own).
DROP = """\
vehicle:
  name: point mass
  mass_kg: 2.0
  inertia_kgm2: {Ixx: 0.1, Iyy: 0.1, Izz: 0.1}
  reference: {area_m2: 0.01, span_m: 0.1, chord_m: 0.1}
  aerodynamics: {model: constant, C_D: 0.02}
earth: {model: flat}
gravity: {model: constant, g_mps2: 9.81}
atmosphere: {model: constant, density_kgpm3: 1.225}
turbulence:
  model: dryden
  direct: {L_u_m: 200, L_v_m: 200, L_w_m: 50, sigma_u_mps: 1.06, sigma_v_mps: 1.06, sigma_w_mps: 0.7}
  wingspan_m: 10
initial:
  position: {north_m: 0, east_m: 0, down_m: -20}
  velocity: {ned_mps: [10, 0, 0]}
simulation: {duration_s: 3, integrator: rk4, step_s: 0.01}
output: {rate_hz: 20}
monte_carlo:
  runs: 7
  seed: 3
  dispersions:
    - {path: initial.position.down_m, distribution: uniform, low: -40, high: -10}
"""

ATTRS = ["format", "complete", "first", "runs_requested", "every_sample", "every_run", "base_seed"]


@pytest.fixture(scope="module")
def drop(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("mctraj") / "drop.yaml"
    path.write_text(DROP)
    return path


def read_file(path: Path) -> dict:
    h5py = pytest.importorskip("h5py")
    with h5py.File(path, "r") as f:
        out = {k: f[k][:] for k in ("trajectories", "run", "samples")}
        out["columns"] = [c.decode() if isinstance(c, bytes) else str(c) for c in f["trajectories"].attrs["columns"]]
        for k in ATTRS:
            v = f.attrs[k]
            out[k] = v.decode() if isinstance(v, bytes) else v
    return out


def cli_file(cli, drop: Path, name: str, *options: str) -> dict:
    out = drop.parent / name
    r = run_cli(cli, "mc", str(drop), "-o", str(drop.parent / (name + ".mc")), "-q", "--threads", "2",
                "--trajectories", str(out), *options)
    if "built without HDF5" in r.stderr:
        pytest.skip("this uavdyn was built without HDF5")
    assert r.returncode == 0, r.stderr
    return read_file(out)


def assert_same(result: dict, file: dict) -> None:
    t = result["trajectories"]
    assert sorted(t) == sorted(file)
    assert t["trajectories"].dtype == np.float64 and t["trajectories"].shape == file["trajectories"].shape
    # Bit for bit, the NaN padding included.
    assert t["trajectories"].tobytes() == file["trajectories"].tobytes()
    for k in ("run", "samples"):
        assert t[k].dtype == np.int64 and np.array_equal(t[k], file[k]), k
    assert t["columns"] == file["columns"]
    for k in ATTRS:
        assert t[k] == file[k], (k, t[k], file[k])


def test_the_arrays_are_the_cli_files_datasets_and_attributes(cli, drop):
    options = {"columns": ["h_m", "gust_w_mps", "v_down_mps"], "every_sample": 2, "every_run": 2}
    file = cli_file(cli, drop, "slice.h5", "--trajectory-columns", "h_m,gust_w_mps,v_down_mps",
                    "--trajectory-every", "2", "--trajectory-every-run", "2", "--first", "1", "--runs", "6")
    result = uavdyn.monte_carlo(drop, first=1, runs=6, threads=3, trajectories=options)
    assert_same(result, file)
    t = result["trajectories"]
    # Runs 2, 4 and 6 of [1, 7); every 2nd sample of the 20 Hz log: time on a 0.1 s grid.
    assert list(t["run"]) == [2, 4, 6] and t["columns"] == ["time_s", "h_m", "gust_w_mps", "v_down_mps"]
    assert t["complete"] == 1 and t["first"] == 1 and t["runs_requested"] == 6 and t["base_seed"] == 3
    for i, n in enumerate(t["samples"]):
        time = t["trajectories"][i, :n, 0]
        np.testing.assert_allclose(time[:-1], 0.1 * np.arange(n - 1), rtol=0, atol=1e-12)
        assert np.all(np.diff(t["trajectories"][i, :n, 1]) < 0)  # falling all the way down
        assert np.isnan(t["trajectories"][i, n:]).all()
    # The runs' gusts differ (their own turbulence seeds).
    assert not np.array_equal(t["trajectories"][0, :5, 2], t["trajectories"][1, :5, 2])
    # The runs table is the one of a call without trajectories.
    plain = uavdyn.monte_carlo(drop, first=1, runs=6, threads=1)
    assert np.array_equal(plain["runs"]["t_end_s"], result["runs"]["t_end_s"])
    assert "trajectories" not in plain


def test_true_saves_the_cli_defaults(cli, drop):
    file = cli_file(cli, drop, "defaults.h5")
    result = uavdyn.monte_carlo(drop, trajectories=True)
    assert_same(result, file)
    assert result["trajectories"]["columns"] == ["time_s", "north_m", "east_m", "h_m", "airspeed_mps"]
    assert "trajectories" not in uavdyn.monte_carlo(drop, runs=1, trajectories=False)


@pytest.mark.parametrize(
    "value, message",
    [
        ("h_m", "trajectories = 'h_m': must be None, True or a dict"),
        ({"colums": ["h_m"]}, "unknown key 'colums' (did you mean 'columns'?)"),
        ({"columns": "h_m"}, 'trajectories["columns"] = \'h_m\': must be a list of log column names'),
        ({"columns": [1, 2]}, 'trajectories["columns"] = [1, 2]: must be a list of log column names'),
        ({"columns": ["h_mm"]}, "column 'h_mm' is not a log column (did you mean 'h_m'?)"),
        ({"columns": ["h_m", "h_m"]}, "column 'h_m' is given twice"),
        ({"every_sample": 0}, 'trajectories["every_sample"] = 0: must be in [1, 10^9]'),
        ({"every_run": 2**70}, 'trajectories["every_run"] = 1180591620717411303424: must be in [1, 10^9]'),
        ({"every_run": 2.0}, 'trajectories["every_run"] = 2.0: must be an int'),
        ({"every_sample": True}, 'trajectories["every_sample"] = True: must be an int'),
    ],
)
def test_bad_values_are_config_errors(drop, value, message):
    with pytest.raises(uavdyn.ConfigError) as e:
        uavdyn.monte_carlo(drop, runs=1, trajectories=value)
    assert message in str(e.value)
