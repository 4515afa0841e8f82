#!/usr/bin/env bash
# Installs formsim into a temporary prefix and builds tests/data/consumer against it.
# Usage: install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR [COMPILER_FLAGS]
set -euo pipefail
build=$1; source=$2; work=$3; flags=${4:-}
rm -rf "$work"; mkdir -p "$work"
prefix=$work/prefix

cmake --install "$build" --prefix "$prefix" >"$work/install.log"
for f in lib/cmake/formsim/formsimConfig.cmake lib/cmake/formsim/FormsimScenarioTests.cmake \
         lib/libformsim_engine.a lib/libformsim_faults.a lib/libformsim_scenarios.a bin/formsim \
         include/formsim/engine/simulation.hpp include/formsim/faults/scheduler.hpp \
         include/formsim/scenarios/loader.hpp include/formsim/scenarios/expectation.hpp \
         share/formsim/scenarios/paper/case1.toml share/formsim/scenarios/sweeps/loss_delay.sweep.toml; do
  [ -e "$prefix/$f" ] || { echo "FAIL: not installed: $f"; exit 1; }
done
[ ! -e "$prefix/share/formsim/scenarios/src" ] || { echo "FAIL: module sources installed with the scenarios"; exit 1; }

# Only the installed package, not this build tree, may be found.
cmake -S "$source/tests/data/consumer" -B "$work/build" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/configure.log" \
  || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/build" -j2 >"$work/build.log" || { cat "$work/build.log"; exit 1; }

out=$("$work/build/consumer" "$prefix/share/formsim/scenarios/paper/case1.toml" simulation.duration=12)
echo "$out"
echo "$out" | grep -Eq '^paper-case1: 240 samples, digest [0-9a-f]{16}, 2 expectations, all passed$' \
  || { echo "FAIL: unexpected consumer output"; exit 1; }
# formsim_add_scenario_tests from the package, running the installed formsim.
ctest --test-dir "$work/build" --output-on-failure >"$work/ctest.log" || { cat "$work/ctest.log"; exit 1; }
grep -q "100% tests passed, 0 tests failed out of 6" "$work/ctest.log" || { cat "$work/ctest.log"; exit 1; }

# examples/embed, as docs/library.md builds it: a live robot loss at 20 s gives the digest of
# the same fault written in the scenario.
cmake -S "$source/examples/embed" -B "$work/embed" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/embed-configure.log" \
  || { cat "$work/embed-configure.log"; exit 1; }
cmake --build "$work/embed" -j2 >"$work/embed-build.log" || { cat "$work/embed-build.log"; exit 1; }
case1=$prefix/share/formsim/scenarios/paper/case1.toml
embedded=$("$work/embed/formsim_embed" "$case1")
echo "$embedded"
scripted=$("$prefix/bin/formsim" run "$case1" --quiet --no-warnings --digest --out "$work/scripted" \
             --set 'faults=[{id = "lost", kind = "robot_loss", at = 20.0, targets = [2], mode = "halt"}]' || true)
echo "$embedded" | grep -Eq "^paper-case1: 1200 samples, formation error [0-9.]+ m at the end, digest $scripted\$" \
  || { echo "FAIL: the embedded run's digest is not the scripted run's ($scripted)"; exit 1; }
# examples/own_scheme, as docs/schemes.md builds it: a scheme of its own, registered by
# name, holds the formation through a shipped leader loss.
cmake -S "$source/examples/own_scheme" -B "$work/own" -DCMAKE_BUILD_TYPE=Release \
      -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >"$work/own-configure.log" \
  || { cat "$work/own-configure.log"; exit 1; }
cmake --build "$work/own" -j2 >"$work/own-build.log" || { cat "$work/own-build.log"; exit 1; }
own=$("$work/own/formsim_own_scheme" "$prefix/share/formsim/scenarios/faults/leader_loss_two_leaders.toml") \
  || { echo "FAIL: own scheme: $own"; exit 1; }
echo "$own"
echo "$own" | grep -Eq "^faults-leader-loss-two-leaders under plain_consensus: 1200 samples, 1 faults, formation error 0\.[0-9]+ m at the end: held$" \
  || { echo "FAIL: unexpected output of examples/own_scheme"; exit 1; }
echo "install + find_package consumer + examples/embed + examples/own_scheme: ok"
