#!/usr/bin/env bash
# packaging.wheel: `pip wheel --no-build-isolation` of uavdyn with the module and the CLI of an
# existing build (UAVDYN_CMAKE_BUILD_DIR, setup.py), offline; then the wheel is installed into a
# fresh venv and used from a folder outside the source tree, with nothing of the build or the
# source on the path: the versions agree, every bundled airframe and verify file is package data,
# the console script `uavdyn` runs the CLI (a trim, and `uavdyn verify` on the wheel's data), and the
# Python tests pass against the installed package (so that a file missing from the wheel fails here).
# Usage: wheel.sh SOURCE_DIR BUILD_DIR WORK_DIR VERSION PYTHON
set -euo pipefail
src=$1 build=$2 work=$3 version=$4 python=$5
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/src" "$work/outside"
# The wheel is made from a copy of what setup.py reads, so that setuptools' build/ folder and
# egg-info stay out of the source tree and no file left over from an earlier build gets in.
cp -r "$src/pyproject.toml" "$src/setup.py" "$src/CMakeLists.txt" "$src/README.md" "$src/data" "$src/python" "$work/src/"
# The verify data (cmake/uavdyn_verify_data.txt lists it; setup.py reads that list).
mkdir -p "$work/src/cmake" "$work/src/examples" "$work/src/tests"
cp "$src/cmake/uavdyn_verify_data.txt" "$work/src/cmake/"
cp -r "$src/examples/nesc" "$work/src/examples/"
cp -r "$src/tests/data" "$work/src/tests/"

"$python" -m venv --system-site-packages "$work/build-venv"
UAVDYN_CMAKE_BUILD_DIR=$build "$work/build-venv/bin/pip" wheel --no-build-isolation --no-deps --no-index \
  --disable-pip-version-check -q -w "$work/dist" "$work/src"
wheels=("$work"/dist/uavdyn-*.whl)
[ ${#wheels[@]} -eq 1 ] && [ -f "${wheels[0]}" ] || fail "expected one wheel in $work/dist, got: ${wheels[*]}"
wheel=${wheels[0]}
case $(basename "$wheel") in
  "uavdyn-$version-"*) ;;
  *) fail "the wheel $(basename "$wheel") does not carry the project version $version" ;;
esac
echo "wheel: $(basename "$wheel") ($(du -k "$wheel" | cut -f1) KiB)"

"$python" -m venv --system-site-packages "$work/venv"
venv=$work/venv
"$venv/bin/pip" install --no-deps --no-index --disable-pip-version-check -q "$wheel"
[ -x "$venv/bin/uavdyn" ] || fail "pip did not install the command uavdyn into $venv/bin"

cd "$work/outside"
unset PYTHONPATH UAVDYN_DATA_DIR UAVDYN_CLI
export PYTHONDONTWRITEBYTECODE=1

# The installed package, not the build tree's, with the project version.
site=$("$venv/bin/python" -c 'import pathlib, uavdyn; print(pathlib.Path(uavdyn.__file__).parent)')
case $site in "$venv"/*) ;; *) fail "uavdyn was imported from $site, not from the venv $venv" ;; esac
got=$("$venv/bin/python" -c 'import uavdyn; print(uavdyn.__version__)')
[ "$got" = "$version" ] || fail "uavdyn.__version__ = $got, the project version is $version"
got=$("$venv/bin/uavdyn" --version)
[ "$got" = "uavdyn $version" ] || fail "uavdyn --version printed '$got', expected 'uavdyn $version'"

# Every bundled airframe is package data, and the installed package's data dir is the one used.
for f in "$src"/data/airframes/*.yaml; do
  cmp -s "$f" "$site/data/airframes/$(basename "$f")" || fail "the wheel lacks data/airframes/$(basename "$f") (or differs)"
done
# Every file of `uavdyn verify` is package data (data/verify/<folder>, cmake/uavdyn_verify_data.txt).
while read -r pattern folder; do
  case $pattern in ''|'#'*) continue ;; esac
  for f in $src/$pattern; do
    cmp -s "$f" "$site/data/verify/$folder/$(basename "$f")" || fail "the wheel lacks data/verify/$folder/$(basename "$f")"
  done
done < "$src/cmake/uavdyn_verify_data.txt"
for f in "$site/_uavdyn.pyi" "$site/py.typed" "$site/_bin/uavdyn"; do
  [ -f "$f" ] || fail "the wheel lacks $(basename "$f")"
done
"$venv/bin/python" - "$site" <<'PY'
import os, sys
import uavdyn
site = sys.argv[1]
assert os.environ["UAVDYN_DATA_DIR"] == os.path.join(site, "data"), os.environ["UAVDYN_DATA_DIR"]
try:
    uavdyn.Model.from_airframe("no-such-airframe")
except uavdyn.ConfigError as e:
    msg = str(e)
else:
    raise SystemExit("an unknown airframe did not raise")
first = msg.split("looked in ")[1]
assert first.startswith(os.path.join(site, "data", "airframes")), msg
tr = uavdyn.trim(uavdyn.Model.from_airframe("zagi"), airspeed_mps=15.0)
assert tr.converged, tr.message
print("python: imports from", site, "and trims the bundled zagi")
PY

# The CLI through the console script, from here, on a bundled airframe.
out=$("$venv/bin/uavdyn" trim aerosonde --airspeed-mps 25 --json) || fail "uavdyn trim aerosonde failed"
echo "$out" | "$venv/bin/python" -c 'import json, sys; d = json.load(sys.stdin); assert d["converged"] is True, d' \
  || fail "uavdyn trim aerosonde: not a converged trim: $out"
echo "cli: uavdyn trim aerosonde converged"

# uavdyn verify from here, on the wheel's own verify data (not the source tree's).
"$venv/bin/uavdyn" verify --json > "$work/verify.json" || { cat "$work/verify.json"; fail "uavdyn verify failed on the wheel"; }
"$venv/bin/python" - "$site" "$work/verify.json" <<'PY' || fail "uavdyn verify: not the wheel's data, or not all passed"
import json, os, sys
site, path = sys.argv[1], sys.argv[2]
d = json.load(open(path))
assert d["passed"] is True and d["failed"] == [], d["failed"]
assert d["data_origin"] == "UAVDYN_DATA_DIR", d["data_origin"]
assert d["reference_dir"] == os.path.join(site, "data", "verify", "reference"), d["reference_dir"]
assert len(d["checks"]) >= 13, len(d["checks"])
print(f"cli: uavdyn verify passed {len(d['checks'])} checks on the wheel's data")
PY
# The F-16 scenarios find their DAVE-ML package beside the wheel's vehicle (nesc/vehicles/F16_S119).
"$venv/bin/uavdyn" sim "$site/data/verify/nesc/atmos_11_f16_trim_subsonic.yaml" --duration-s 0.1 --no-output -q \
  || fail "the wheel's F-16 scenario does not load its DAVE-ML model"
echo "cli: the wheel's F-16 scenario loads its DAVE-ML model"

# Python tests against the installed package and its console script (the examples and the stub
# they compare with come from the source tree, UAVDYN_SOURCE_DIR): a subset that touches every
# module of the package, its stubs and data, the `python3 -m uavdyn` commands and the CLI (the
# whole suite runs on the build tree in python_pytest; here it would add minutes to CI).
tests=(test_package.py test_stub_matches_module.py test_scenarios.py test_simulate.py test_analysis.py
       test_plot.py test_frames.py test_rotations.py test_loop.py)
UAVDYN_SOURCE_DIR=$src UAVDYN_CLI=$venv/bin/uavdyn PYTEST_ADDOPTS= MPLBACKEND=Agg \
  "$venv/bin/python" -m pytest "${tests[@]/#/$src/python/tests/}" -q -p no:cacheprovider --rootdir="$src"
