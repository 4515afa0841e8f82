#!/usr/bin/env bash
# The command line's contract: help for every command, exit codes 0/1/2, error messages
# that name the file and line, nothing written for bad input, repeatable digests.
# Usage: command_line_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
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
