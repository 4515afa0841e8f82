#!/usr/bin/env bash
# The command line's contract: help for every command, exit codes 0/1/2, error messages
# that name the file and line, nothing written for bad input, repeatable digests.
# Usage: command_line_test.sh FORMSIM PROJECT_DIR WORK_DIR [render]
#   render: formsim was built with the renderer (frames and video are tested too).
set -u
formsim=$1; project=$2; work=$3; render=${4:-}
source "$(dirname "$0")/check_lib.sh"
case1=$project/scenarios/paper/case1.toml

check "top-level help" expect_code 0 "$formsim" --help
check "version" expect_code 0 "$formsim" --version
for c in run validate graph; do
  check "$c --help" expect_code 0 "$formsim" "$c" --help
  check "$c --help describes options" grep -q -- "--set" "$work/out"
done
check "no command is bad input" expect_code 2 "$formsim"
check "unknown option is bad input" expect_code 2 "$formsim" run "$case1" --no-such-option

check "validate a good file" expect_code 0 "$formsim" validate "$case1"

# A broken file: an unknown key on line 3, and a wrong type on line 5.
cat >"$work/broken.toml" <<'TOML'
[simulation]
duration = 10
physics_stepp = 0.01
[estimation]
gamma = "fast"
TOML
check "validate a broken file" expect_code 2 "$formsim" validate "$work/broken.toml"
check "error names file and line 3" grep -q "broken.toml:3:" "$work/err"
check "error says did you mean" grep -q "did you mean" "$work/err"
check "error names line 5" grep -q "broken.toml:5:" "$work/err"
check "run a broken file" expect_code 2 "$formsim" run "$work/broken.toml" --out "$work/broken-run"
check "nothing written for bad input" test ! -e "$work/broken-run/summary.json"
check "bad --set is bad input" expect_code 2 "$formsim" run "$case1" --set estimation.gama=1 --out "$work/x"
check "bad --set suggests" grep -q "gamma" "$work/err"
check "--set into a missing array" expect_code 2 "$formsim" run "$case1" --set faults.0.delay=0.3 --out "$work/x"
check "says there is no fault 0" grep -q "faults.0: the scenario has no fault 0: it has no \`faults\` at all" "$work/err"
check "and not a wrong type" test -z "$(grep "expected an array of tables" "$work/err")"

# Sweep files among scenario files are checked as sweeps.
sweep=$project/scenarios/sweeps/loss_delay.sweep.toml
check "validate a sweep" expect_code 0 "$formsim" validate "$sweep"
check "validate says it is a sweep and how to run it" \
  grep -q "loss_delay.sweep.toml: ok (sweep loss-x-delay: 40 runs of two_leaders_comm.toml, axes loss x delay; run it with formsim sweep .*loss_delay.sweep.toml --out DIR)" "$work/out"
check "validate every shipped file" expect_code 0 "$formsim" validate "$project"/scenarios/*/*.toml
cat >"$work/bad.sweep.toml" <<TOML
[sweep]
scenario = "$project/scenarios/sweeps/two_leaders_comm.toml"
[[axes]]
name = "delay"
key = "faults.delay.delay"
values = [0.05, -1.0]
TOML
check "validate a sweep with a bad point" expect_code 2 "$formsim" validate "$work/bad.sweep.toml"
check "the bad point is named" grep -q "bad.sweep.toml: point delay=-1: .*must be between 0 and 1000" "$work/err"
check "check skips a sweep, saying how to run it" expect_code 0 "$formsim" check "$sweep"
check "check's line" grep -q "is a sweep (sweep loss-x-delay: 40 runs .*), not run here; run it with formsim sweep" "$work/err"
check "check refuses a bad sweep" expect_code 2 "$formsim" check "$work/bad.sweep.toml" "$case1"

# Warnings go to stderr with or without -q; --no-warnings drops them (events.jsonl keeps them).
check "a warning with -q" expect_code 0 "$formsim" run "$case1" -q --set trajectory.width=2 --duration 1 --out "$work/w1"
check "is printed" grep -q "warning: trajectory.width" "$work/err"
check "--no-warnings" expect_code 0 "$formsim" run "$case1" -q --no-warnings --set trajectory.width=2 --duration 1 --out "$work/w2"
check "prints nothing" test ! -s "$work/err"
check "the warning is still logged" grep -q '"type":"warning"' "$work/w2/events.jsonl"
check "check --no-warnings" expect_code 0 "$formsim" check "$case1" -q --no-warnings --set trajectory.width=2 --set simulation.duration=11
check "check prints nothing" test ! -s "$work/err"

# Frame sizes and existing outputs are bad input, found before anything runs.
check "malformed --size" expect_code 2 "$formsim" run "$case1" --size 12x --frames "$work/f0" --out "$work/x"
if [ "$render" = render ]; then
  check "odd --size with a video" expect_code 2 "$formsim" run "$case1" --size 1279x720 --video "$work/odd.mp4" --out "$work/x"
  check "says a video needs even sizes" grep -q "needs an even frame size, got 1279x720 (try 1280x720)" "$work/err"
  mkdir -p "$work/frames-there"
  check "existing frames" expect_code 2 "$formsim" run "$case1" --frames "$work/frames-there" --duration 1 --out "$work/x"
  check "the message names --overwrite" grep -q -- "already exists: choose another path, or pass --overwrite" "$work/err"
  check "--overwrite: not a folder formsim wrote" expect_code 2 "$formsim" run "$case1" --frames "$work/frames-there" --overwrite \
    --size 64x36 --duration 0.2 --out "$work/x" -q
  check "--overwrite: says why" grep -q "is not a frames folder formsim wrote" "$work/err"
  rmdir "$work/frames-there"
  check "frames written" expect_code 0 "$formsim" run "$case1" --frames "$work/frames-there" --size 64x36 --duration 0.2 --out "$work/x" -q
  check "--overwrite replaces them" expect_code 0 "$formsim" run "$case1" --frames "$work/frames-there" --overwrite \
    --size 64x36 --duration 0.2 --out "$work/x" -q
  # Output folders get 0777 less the umask, as mkdir gives, not 0700.
  for mask in 022 027; do
    (umask $mask; "$formsim" run "$case1" -q --duration 0.2 --size 64x36 --frames "$work/frames-$mask" --out "$work/run-$mask")
    want=$(printf '%o' $((0777 & ~8#$mask)))
    check "frames folder under umask $mask" test "$(stat -c %a "$work/frames-$mask")" = "$want"
    check "run folder under umask $mask" test "$(stat -c %a "$work/run-$mask")" = "$want"
  done
fi

check "graph" expect_code 0 "$formsim" graph "$case1"
check "graph verdict" grep -q "spanning tree from the leaders: yes" "$work/out"
check "graph dot" expect_code 0 "$formsim" graph "$case1" --dot
check "dot output" grep -q "^digraph" "$work/out"

check "run case 1" expect_code 0 "$formsim" run "$case1" --out "$work/run1" --digest --quiet
digest1=$(cat "$work/out")
check "digest printed" grep -Eq '^[0-9a-f]{16}$' "$work/out"
check "outputs complete" test -s "$work/run1/summary.json" -a -s "$work/run1/timeseries.csv" -a -s "$work/run1/events.jsonl"
check "no partial files" test -z "$(ls -A "$work/run1" | grep partial)"
check "run again" expect_code 0 "$formsim" run "$case1" --out "$work/run2" --digest --quiet
check "same digest twice" test "$digest1" = "$(cat "$work/out")"
check "same timeseries twice" cmp -s "$work/run1/timeseries.csv" "$work/run2/timeseries.csv"
check "--duration" expect_code 0 "$formsim" run "$case1" --out "$work/short" --duration 2 --quiet
check "--duration shortens" grep -q '"steps": 200' "$work/short/summary.json"

finish
