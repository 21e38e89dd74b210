# Extra libraries of test_io: the fuzz targets' entry functions (fuzz/CMakeLists.txt), which
# test_fuzz_regressions.cpp feeds the saved fuzz inputs through.
set(extra_libs uavdyn_fuzz_entries)
