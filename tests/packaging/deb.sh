#!/usr/bin/env bash
# packaging.deb: `cpack -G DEB` of a build, extracted with `dpkg-deb -x` into a temporary root (no
# dpkg -i: nothing on this machine changes); then, against that root only, the find_package
# consumer (tests/consumer/project) configures, builds and runs, the CLI runs on a bundled
# airframe, `uavdyn verify` passes on the package's verify data, and Debian's python3 imports the
# module (PYTHONPATH into the root).
# Usage: deb.sh SOURCE_DIR BUILD_DIR WORK_DIR VERSION PREFIX LIBDIR CXX PYTHONDIR
# (PYTHONDIR relative to PREFIX; empty when the build has no Python module)
set -euo pipefail
src=$1 build=$2 work=$3 version=$4 prefix=$5 libdir=$6 cxx=$7 pythondir=${8:-}
fail() { echo "FAIL: $*" >&2; exit 1; }

rm -rf "$work"
mkdir -p "$work/outside"
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work/deb" > "$work/cpack.log" 2>&1 \
  || { cat "$work/cpack.log"; fail "cpack -G DEB failed"; }
debs=("$work"/deb/uavdyn_*.deb)
[ ${#debs[@]} -eq 1 ] && [ -f "${debs[0]}" ] || fail "expected one .deb in $work/deb, got: ${debs[*]}"
deb=${debs[0]}
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB)"
got=$(dpkg-deb -f "$deb" Version)
[ "$got" = "$version" ] || fail "the package's Version is $got, the project version is $version"
depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
echo "Recommends: $(dpkg-deb -f "$deb" Recommends)"
# libxml2 is opened with dlopen (dpkg-shlibdeps cannot see it): the package must name it itself.
case $depends in *libxml2*) ;; *) fail "the package's Depends lack libxml2 (DAVE-ML): $depends" ;; esac

root=$work/root
dpkg-deb -x "$deb" "$root"
r=$root$prefix
for f in "include/uavdyn/math/euler.hpp" "$libdir/libuavdyn.a" "$libdir/cmake/uavdyn/uavdynConfig.cmake" \
         "$libdir/cmake/uavdyn/uavdynConfigVersion.cmake" "bin/uavdyn"; do
  [ -f "$r/$f" ] || fail "the package lacks $prefix/$f"
done
for f in "$src"/data/airframes/*.yaml; do
  cmp -s "$f" "$r/share/uavdyn/airframes/$(basename "$f")" || fail "the package lacks share/uavdyn/airframes/$(basename "$f")"
done
while read -r pattern folder; do  # `uavdyn verify`'s data, cmake/uavdyn_verify_data.txt
  case $pattern in ''|'#'*) continue ;; esac
  for f in $src/$pattern; do
    cmp -s "$f" "$r/share/uavdyn/verify/$folder/$(basename "$f")" \
      || fail "the package lacks share/uavdyn/verify/$folder/$(basename "$f")"
  done
done < "$src/cmake/uavdyn_verify_data.txt"
grep -q "PACKAGE_VERSION \"$version\"" "$r/$libdir/cmake/uavdyn/uavdynConfigVersion.cmake" \
  || fail "uavdynConfigVersion.cmake does not say version $version"

cd "$work/outside"
unset PYTHONPATH UAVDYN_DATA_DIR

# The C++ consumer, with the root as its only prefix.
cmake -S "$src/tests/consumer/project" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$r" -DCMAKE_CXX_COMPILER="$cxx" \
  -DCMAKE_BUILD_TYPE=Release -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON > "$work/consumer.log" 2>&1 \
  || { cat "$work/consumer.log"; fail "the consumer did not configure against the package"; }
grep -q "^uavdyn_DIR:PATH=$r/$libdir/cmake/uavdyn\$" "$work/consumer/CMakeCache.txt" \
  || fail "the consumer found another uavdyn: $(grep '^uavdyn_DIR' "$work/consumer/CMakeCache.txt")"
cmake --build "$work/consumer" >> "$work/consumer.log" 2>&1 || { cat "$work/consumer.log"; fail "the consumer did not build"; }
"$work/consumer/uavdyn_consumer" | grep -q "consumer ok" || fail "the consumer built against the package failed"
echo "c++: the find_package consumer builds and runs against the package"

# The CLI: the version, and the package's airframes (the installed look-up is $prefix/share/uavdyn,
# the folder that the package fills; here the root's copy is named by UAVDYN_DATA_DIR).
got=$("$r/bin/uavdyn" --version)
[ "$got" = "uavdyn $version" ] || fail "uavdyn --version printed '$got'"
msg=$("$r/bin/uavdyn" trim no-such-airframe 2>&1 || true)
case $msg in *"$prefix/share/uavdyn/airframes"*) ;; *) fail "the CLI does not look in $prefix/share/uavdyn: $msg" ;; esac
UAVDYN_DATA_DIR=$r/share/uavdyn "$r/bin/uavdyn" trim aerosonde --airspeed-mps 25 > "$work/trim.txt" \
  || fail "uavdyn trim aerosonde failed with the package's airframes"
echo "cli: the packaged uavdyn trims the packaged aerosonde"
UAVDYN_DATA_DIR=$r/share/uavdyn "$r/bin/uavdyn" verify > "$work/verify.txt" \
  || { cat "$work/verify.txt"; fail "uavdyn verify failed on the package's data"; }
grep -q "^verify data (UAVDYN_DATA_DIR): $r/share/uavdyn/verify/nesc, $r/share/uavdyn/verify/reference\$" "$work/verify.txt" \
  || { cat "$work/verify.txt"; fail "uavdyn verify did not read the package's data"; }
tail -n 1 "$work/verify.txt"
echo "cli: the packaged uavdyn verify passes on the packaged data"
# The F-16 scenarios find their DAVE-ML package beside the installed vehicle (nesc/vehicles/F16_S119).
"$r/bin/uavdyn" sim "$r/share/uavdyn/verify/nesc/atmos_11_f16_trim_subsonic.yaml" --duration-s 0.1 --no-output -q \
  || fail "the packaged F-16 scenario does not load its DAVE-ML model"
echo "cli: the packaged F-16 scenario loads its DAVE-ML model"

# The module, for Debian's python3.
if [ -n "$pythondir" ]; then
  [ -d "$r/$pythondir/uavdyn" ] || fail "the package lacks the Python package in $prefix/$pythondir"
  PYTHONPATH=$r/$pythondir UAVDYN_DATA_DIR=$r/share/uavdyn /usr/bin/python3 - "$r/$pythondir" "$version" <<'PY'
import os, sys
import uavdyn
where, version = sys.argv[1], sys.argv[2]
assert os.path.dirname(os.path.dirname(uavdyn.__file__)) == where, uavdyn.__file__
assert uavdyn.__version__ == version, uavdyn.__version__
tr = uavdyn.trim(uavdyn.Model.from_airframe("aerosonde"), airspeed_mps=25.0)
assert tr.converged, tr.message
print("python: Debian's python3 imports uavdyn", uavdyn.__version__, "from the package and trims the aerosonde")
PY
fi
