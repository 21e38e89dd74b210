"""Every example of examples/python runs and checks itself (each asserts its own independent
results); the plots they write are valid PNG files."""

from __future__ import annotations

import pytest

from conftest import ROOT, run_python

EXAMPLES = sorted((ROOT / "examples" / "python").glob("*.py"))


def test_there_are_examples():
    assert {p.name for p in EXAMPLES} >= {"wind_triangle_demo.py", "closed_loop_drop.py", "aerosonde_attitude_hold.py",
                                          "trim_and_modes.py", "doublet_response.py"}


@pytest.mark.parametrize("example", EXAMPLES, ids=lambda p: p.name)
def test_example_runs(example, tmp_path):
    png = tmp_path / (example.stem + ".png")
    r = run_python(str(example), "--plot", str(png), cwd=tmp_path)
    assert r.returncode == 0, f"{example.name} failed:\n{r.stdout}\n{r.stderr}"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
