#!/usr/bin/env bash
# formsim check: the table, exit codes (0 pass, 1 failure, 2 bad input), JUnit XML written
# atomically, and results that do not depend on --jobs.
# Usage: check_command_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
source "$(dirname "$0")/check_lib.sh"
case1=$project/scenarios/paper/case1.toml
lossy=$project/tests/data/expectations/lossy_pair.toml

check "check --help" expect_code 0 "$formsim" check --help
check "check a passing scenario" expect_code 0 "$formsim" check "$case1"
check "table header" grep -Eq '^scenario +seed +expectation +result +measured +margin$' "$work/out"
check "table row" grep -Eq '^paper-case1 +1 +formation error <= 1 cm after 10 s +pass ' "$work/out"

check "a failing expectation exits 1" expect_code 1 "$formsim" check "$lossy" --seeds 1..2 --junit "$work/junit.xml"
check "the failure is named" grep -q "FAILED: test-lossy-pair .* seed 2: an impossible bound: measured" "$work/err"
check "rows per seed" test "$(grep -c '^test-lossy-pair ' "$work/out")" -eq 6
check "skipped row" grep -Eq 'after the end +skip' "$work/out"
check "negative margin" grep -Eq 'an impossible bound +FAIL +[0-9.e-]+ +-' "$work/out"
check "junit written" test -s "$work/junit.xml"
check "junit counts" grep -q '<testsuites name="formsim check" tests="6" failures="2" errors="0" skipped="2">' "$work/junit.xml"
check "junit escapes" grep -q 'name="estimate &amp; formation &lt;within&gt; 10 cm \[seed 1\]"' "$work/junit.xml"
check "junit failure" grep -q '<failure message="measured ' "$work/junit.xml"
check "junit closes" test "$(tail -n 1 "$work/junit.xml")" = "</testsuites>"
check "junit atomic" test -z "$(ls -A "$work" | grep partial)"

check "bad --seeds is bad input" expect_code 2 "$formsim" check "$case1" --seeds 5..2
check "bad --set is bad input" expect_code 2 "$formsim" check "$case1" --set expect.0.max_belw=1
check "bad --set names the key" grep -q "max_belw" "$work/err"
cat >"$work/bad.toml" <<'TOML'
[[robots]]
id = 1
role = "leader"
start = [0.0, 0.0, 0.0]
offset = [0.0, 0.0]
[[expect]]
metric = "formation_error_m"
max_below = 0.1
fault = "nope"
TOML
check "bad expectation is bad input" expect_code 2 "$formsim" check "$work/bad.toml" "$case1"
check "bad expectation has its line" grep -q "bad.toml:9:" "$work/err"
check "nothing run on bad input" test ! -s "$work/out"

# Results do not depend on --jobs: digests, tables and JUnit (full-precision margins) agree.
files=("$lossy" "$project/scenarios/faults/bursty_loss.toml" "$project/scenarios/faults/random_robot_loss.toml")
"$formsim" check "${files[@]}" --seeds 1..3 --jobs 1 --junit "$work/j1.xml" --set simulation.duration=30 >"$work/t1" 2>/dev/null
"$formsim" check "${files[@]}" --seeds 1..3 --jobs 2 --junit "$work/j2.xml" --set simulation.duration=30 >"$work/t2" 2>/dev/null
"$formsim" check "${files[@]}" --seeds 1..3 --jobs 1 --print-digests --set simulation.duration=30 >"$work/d1" 2>/dev/null
"$formsim" check "${files[@]}" --seeds 1..3 --jobs 2 --print-digests --set simulation.duration=30 >"$work/d2" 2>/dev/null
check "same table for --jobs 1 and 2" cmp -s "$work/t1" "$work/t2"
check "same junit for --jobs 1 and 2" cmp -s "$work/j1.xml" "$work/j2.xml"
check "same digests for --jobs 1 and 2" cmp -s "$work/d1" "$work/d2"
check "nine digests" test "$(grep -Ec '^[a-z0-9-]+ [0-9]+ [0-9a-f]{16}$' "$work/d1")" -eq 9
check "seeds differ" test "$(cut -d' ' -f3 "$work/d1" | sort -u | wc -l)" -ge 7

# Pinned digests: a match passes, a mismatch fails and says how to regenerate.
check "update digests" expect_code 0 "$formsim" check "$case1" --update-digests "$work/pins.txt"
check "pins header" grep -q "^# Pinned to Box2D 2\." "$work/pins.txt"
check "digests match" expect_code 0 "$formsim" check "$case1" --digests "$work/pins.txt"
sed -i 's/ [0-9a-f]\{16\}$/ 0123456789abcdef/' "$work/pins.txt"
check "digest mismatch fails" expect_code 1 "$formsim" check "$case1" --digests "$work/pins.txt"
check "mismatch says regenerate" grep -q "regenerate" "$work/err"

finish
