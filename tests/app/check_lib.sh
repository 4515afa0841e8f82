# Sourced by the command tests: `check NAME CONDITION...` counts a pass or prints a
# failure, `expect_code CODE COMMAND...` runs a command with its output in $work/out and
# $work/err and says when its exit code is not CODE, `finish` prints the counts and sets
# the test's exit status. Expects formsim, project and work set; empties $work.
rm -rf "$work"; mkdir -p "$work"
failures=0; passes=0
check() {  # check NAME CONDITION...
  local name=$1; shift
  if "$@"; then passes=$((passes + 1)); else echo "FAIL: $name"; failures=$((failures + 1)); fi
}
expect_code() {  # expect_code CODE command...
  local want=$1; shift
  "$@" >"$work/out" 2>"$work/err"; local got=$?
  # Under the sanitizers, LeakSanitizer's own tracer now and then crashes at exit ("Tracer
  # caught signal 11", then this line; a known, intermittent fault of the runtime, seen on
  # CI in processes that loaded OSMesa). That says nothing about the program: run it once
  # more. A leak found is reported differently ("detected memory leaks") and still fails.
  if grep -q "LeakSanitizer has encountered a fatal error" "$work/err"; then
    echo "  (LeakSanitizer's tracer crashed; running again: $1)"
    "$@" >"$work/out" 2>"$work/err"; got=$?
  fi
  [ "$got" -eq "$want" ] || { echo "  exit $got, wanted $want: $*"; sed 's/^/  | /' "$work/err" | head -8; return 1; }
}
# wait_for SECONDS CONDITION...: true as soon as the condition holds, false when it still
# does not after that many seconds. For a state a check needs (a file written, a lock
# held), never a fixed sleep: a loaded machine or the sanitizers make any guess too short.
wait_for() {
  local limit=$1 i; shift
  for i in $(seq 1 $((limit * 50))); do
    "$@" && return 0
    sleep 0.02
  done
  echo "  still not so after $limit s: $*"
  return 1
}
finish() {
  echo "$passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
