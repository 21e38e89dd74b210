# The CLI starts without its heavy optional libraries (issue #22, start-up): libxml2 (with ICU),
# MPI and HDF5 are opened with dlopen when first used, never linked, so `uavdyn sim` does not map
# and relocate them. That they still load when used is tested where they are used: DAVE-ML by
# verify.sh (the F-16 cases), MPI by mc_mpi.sh, HDF5 by mc_trajectories.sh.
source "$(dirname "${BASH_SOURCE[0]}")/common.bash" "$@"

libs=$(ldd "$UAVDYN")
for lib in libxml2 libicu libmpi libopen-pal libhwloc libhdf5 libcurl; do
  if grep -F "$lib" <<<"$libs" >/dev/null; then
    fail "uavdyn links $lib, which it should open with dlopen when first used: $(grep -F "$lib" <<<"$libs")"
  fi
done

# Only the named command's options are built; the others still parse and run.
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" geo2ned --help
expect_rc 0 "uavdyn geo2ned --help"
contains "$TMP/out.txt" "geo2ned" "uavdyn geo2ned --help"
run_cmd "$TMP/out.txt" "$TMP/err.txt" "$UAVDYN" simm
expect_rc 2 "uavdyn simm"
contains "$TMP/err.txt" "did you mean 'sim'" "uavdyn simm"
contains "$TMP/err.txt" "verify" "uavdyn simm (the list of commands)"
