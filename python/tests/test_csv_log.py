"""read_csv_log (the C++ reader uavdyn/io/csv_log_reader.hpp): values read back bit for bit from
text written independently here (Python's repr is also the shortest round-trip form), the
non-finite spellings of the log writer, and each error with its exception and message."""

from __future__ import annotations

import math
import random
import struct

import numpy as np
import pytest

import uavdyn


def write_log(path, names, rows, status="completed: reached the end time t = 1 s"):
    lines = [",".join(names)] + [",".join(repr(v) for v in row) for row in rows] + [f"# status: {status}"]
    path.write_text("\n".join(lines) + "\n")


def random_double(rng):
    """A finite double from random bits: every exponent, subnormals included."""
    while True:
        v = struct.unpack("<d", rng.getrandbits(64).to_bytes(8, "little"))[0]
        if math.isfinite(v):
            return v


def test_values_read_back_bit_for_bit(tmp_path):
    rng = random.Random(2026)
    names = ["time_s", "a", "b", "c"]
    rows = [[float(i)] + [random_double(rng) for _ in range(3)] for i in range(200)]
    p = tmp_path / "log.csv"
    write_log(p, names, rows)
    res = uavdyn.read_csv_log(p)
    assert res.column_names == tuple(names)
    assert res.data.shape == (200, 4) and res.samples == 200
    expected = np.array(rows)
    assert expected.tobytes() == res.data.tobytes()
    assert (res.reason, res.message) == ("completed", "reached the end time t = 1 s")
    assert res.t_end_s == 199.0 and res.steps is None
    assert not res.data.flags.writeable


def test_non_finite_values_as_the_writer_spells_them(tmp_path):
    p = tmp_path / "log.csv"
    p.write_text("time_s,h_m\n0,nan\n1,-nan\n2,inf\n3,-inf\n# status: nonfinite: h_m became NaN at t = 3 s\n")
    res = uavdyn.read_csv_log(p)
    h = res["h_m"]
    assert math.isnan(h[0]) and math.isnan(h[1]) and math.copysign(1.0, h[1]) == -1.0
    assert h[2] == math.inf and h[3] == -math.inf
    assert res.reason == "nonfinite"


def test_empty_message_and_no_rows(tmp_path):
    p = tmp_path / "log.csv"
    p.write_text("time_s,h_m\n# status: completed: \n")
    res = uavdyn.read_csv_log(p)
    assert res.data.shape == (0, 2) and (res.reason, res.message) == ("completed", "")
    assert math.isnan(res.t_end_s)


@pytest.mark.parametrize(
    "text, message",
    [
        ("", r"log.csv:1: no header line"),
        ("# status: completed: x\n", r"log.csv:1: no header line"),
        ("time_s,,h_m\n# status: completed: x\n", r"log.csv:1: column 2 of the header is empty"),
        ("time_s,h_m,time_s\n# status: completed: x\n", r"log.csv:1: column 3 'time_s' has the name of column 1"),
        ("time_s,h_m\n0,1,2\n# status: completed: x\n", r"log.csv:2: 3 values, the header names 2 columns"),
        ("time_s,h_m\n0\n# status: completed: x\n", r"log.csv:2: 1 values, the header names 2 columns"),
        ("time_s,h_m\n0,NaN\n# status: completed: x\n", r"log.csv:2: column 2 \(h_m\) = 'NaN': not a number"),
        ("time_s,h_m\n0, 1\n# status: completed: x\n", r"log.csv:2: column 2 \(h_m\) = ' 1': not a number"),
        ("time_s,h_m\n0,1e999\n# status: completed: x\n", r"log.csv:2: column 2 \(h_m\) = '1e999': not a number"),
        ("time_s,h_m\n0,+1\n# status: completed: x\n", r"log.csv:2: column 2 \(h_m\) = '\+1': not a number"),
        ("time_s,h_m\n0,1\n", r"log.csv:3: no '# status: REASON: MESSAGE' line"),
        ("time_s,h_m\n0,1\n\n# status: completed: x\n", r"log.csv:3: a blank line among the rows"),
        ("time_s,h_m\n# note\n# status: completed: x\n", r"log.csv:2: '# note': a comment among the rows"),
        ("time_s,h_m\n# status: completed\n", r"log.csv:2: '# status: completed': expected '# status: REASON"),
        ("time_s,h_m\n# status: completed: x\n0,1\n", r"log.csv:3: a line after the status line"),
    ],
)
def test_errors_name_the_line(tmp_path, text, message):
    p = tmp_path / "log.csv"
    p.write_text(text)
    with pytest.raises(uavdyn.ConfigError, match=message):
        uavdyn.read_csv_log(p)


def test_missing_file_and_not_a_file(tmp_path):
    with pytest.raises(FileNotFoundError):
        uavdyn.read_csv_log(tmp_path / "missing.csv")
    (tmp_path / "dangling.csv").symlink_to(tmp_path / "nowhere.csv")
    with pytest.raises(FileNotFoundError):
        uavdyn.read_csv_log(tmp_path / "dangling.csv")
    with pytest.raises(ValueError, match="is a directory"):
        uavdyn.read_csv_log(tmp_path)


def test_crlf_line_ends(tmp_path):
    p = tmp_path / "log.csv"
    p.write_bytes(b"time_s,h_m\r\n0,1.5\r\n# status: ground: reached the ground\r\n")
    res = uavdyn.read_csv_log(p)
    assert res["h_m"][0] == 1.5 and res.message == "reached the ground"
