# Sourced by demo.sh and test.sh (and by tests/scripts/demo_then_test.sh): how each
# configures a build folder, in one place, so that either script can run first on the
# same build/ and the test can check what each leaves in the cache. Run from the
# repository root. Both use the same compiler flags, so running one after the other
# rebuilds nothing that is already built.

# Line tables only (-g1): backtraces keep file and line, and a typical test file compiles
# in 3.3 s instead of 5.6 s with full debug information.
# Unity builds (CMake merges each target's sources into batches of 8, the engine's into
# one): most of a file's compile time is spent parsing the same headers (Eigen, GoogleTest,
# the standard library), so a full build takes far fewer CPU minutes, and the engine's
# small functions inline into the loops over robots (5-7 % of a step at 1,000 robots). A
# developer's own build folder can leave it off for the shortest rebuild of one file.
formsim_common_flags=(-DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O3 -g1"
  -DCMAKE_UNITY_BUILD=ON)

# The command only: no test or benchmark targets to configure.
formsim_configure_demo() {  # formsim_configure_demo BUILD_DIR
  cmake -S . -B "$1" "${formsim_common_flags[@]}" -DFORMSIM_BUILD_TESTS=OFF -DFORMSIM_BUILD_BENCH=OFF >/dev/null
}

# Everything the suite runs, whatever an earlier configure (demo.sh's, a developer's)
# left in the cache: options given on the command line replace cached values. The Python
# module is asked for, so that a missing pybind11 fails the configure instead of leaving
# the Python suite out.
formsim_configure_suite() {  # formsim_configure_suite BUILD_DIR
  cmake -S . -B "$1" "${formsim_common_flags[@]}" -DFORMSIM_BUILD_APP=ON -DFORMSIM_BUILD_TESTS=ON \
    -DFORMSIM_BUILD_BENCH=ON -DFORMSIM_BUILD_PYTHON=ON -DFORMSIM_SANITIZE=OFF >/dev/null
}
