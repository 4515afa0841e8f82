#!/usr/bin/env bash
# No value, flag or file may crash formsim, escape its folder or exhaust the
# machine. One group of checks per class of failure, numbered as in the README's "Reliability" table.
# Usage: hostile_input_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
source "$(dirname "$0")/check_lib.sh"
case1=$project/scenarios/paper/case1.toml
grid=$project/scenarios/examples/grid100.toml
partition=$project/scenarios/faults/partition.toml
has() { grep -q -- "$1" "$work/err"; }
# Waits (up to 10 s) until process $1 handles SIGTERM (bit 15 of SigCgt), so that a signal
# sent next tests formsim's handler, not how fast a loaded machine starts a process.
catches_term() {
  local i
  for i in $(seq 1 1000); do
    local mask; mask=$(awk '/^SigCgt:/ {print $2}' "/proc/$1/status" 2>/dev/null) || return 0
    [ -n "$mask" ] && (( 0x$mask & 0x4000 )) && return 0
    sleep 0.01
  done
}
no_raw_escape() { ! grep -q $'\x1b' "$work/out" "$work/err"; }

# 1. Values that reached Box2D's asserts are refused by the loader, located.
sed '62s/.*/start = [1e308, 0.424264, 0.0]/' "$case1" >"$work/far.toml"
check "1 start 1e308" expect_code 2 "$formsim" validate "$work/far.toml"
check "1 start located" has "far.toml:62:10: error: robots\[0\].start\[0\]: must be between -10000 and 10000"
for set in 'robots.0.start=[0,0,1e300]' 'robot_types.amigobot.length=1e-320' \
           'robot_types.amigobot.width=9.2e18' 'robot_types.amigobot.axle_offset=-1e308' \
           'world.walls=[{from=[0,0],to=[1,0],thickness=9223372036854775807}]'; do
  check "1 refused: $set" expect_code 2 "$formsim" run "$case1" --out "$work/x" --set "$set"
  check "1 no partials: $set" test ! -e "$work/x"
done
check "1 gains overflow: exit 1" expect_code 1 "$formsim" run "$case1" --out "$work/nan" --set estimation.gamma=1e6
check "1 names robot, sample, quantity" grep -Eq "robot [0-9]+: the .* is not a finite number at sample [0-9]+" "$work/err"
check "1 event in events.jsonl" grep -q '"type":"non_finite","robot":[0-9]*,"quantity"' "$work/nan/events.jsonl"
check "1 no nan in timeseries" test -z "$(grep -il nan "$work/nan/timeseries.csv")"
check "1 no summary.json" test ! -e "$work/nan/summary.json"

# 2. Durations that overflowed the sample count.
for d in 1e20 1e308 9223372036854775807; do
  check "2 duration $d" expect_code 2 "$formsim" run "$case1" --out "$work/x" --set simulation.duration=$d
  check "2 duration $d names limit" has "above the limit of 100000000; raise it with \[limits\] max_steps"
done

# 3. Command-line numbers: exact, finite, in range, and named.
check "3 --duration nan" expect_code 2 "$formsim" run "$case1" --out "$work/x" --duration nan
check "3 --fps nan" expect_code 2 "$formsim" run "$case1" --out "$work/x" --frames "$work/f" --fps nan
check "3 graph --at nan" expect_code 2 "$formsim" graph "$case1" --at nan
check "3 --duration 4e-7 not 0" expect_code 2 "$formsim" run "$case1" --out "$work/x" --duration 0.0000004
check "3 --duration 4e-7 reported" has "4e-07 s is shorter than half a controller period"
check "3 --duration exact" expect_code 0 "$formsim" run "$case1" --out "$work/exact" --duration 1.23456789 --quiet
check "3 --duration not rounded" has "(duration 1.23456789 s)"
check "3 --seed too big" expect_code 2 "$formsim" run "$case1" --out "$work/x" --seed 99999999999999999999
check "3 --set argument named" expect_code 2 "$formsim" run "$case1" --out "$work/x" --set simulation.physics_step=1e-320
check "3 --set argument in message" has "^--set simulation.physics_step=1e-320: error: simulation.physics_step"

# 4. Bounds before anything runs, signals, full disks.
start=$(date +%s%N)
check "4 --fps 1e10 exits 2" expect_code 2 timeout 20 "$formsim" run "$partition" --duration 0.2 --frames "$work/F" --size 64x64 --fps 1e10
check "4 --fps 1e10 at once" test $(( ($(date +%s%N) - start) / 1000000 )) -lt 5000
check "4 --fps 1e10 wrote nothing" test ! -e "$work/F"
check "4 --fps 1e-300" expect_code 2 "$formsim" run "$case1" --out "$work/x" --frames "$work/F" --fps 1e-300
check "4 no frame said" has "gives no frame"
check "4 frames over the limit" expect_code 2 "$formsim" run "$case1" --out "$work/x" --frames "$work/F" --fps 240 --duration 1000
check "4 frames limit named" has "above the limit of 100000; raise it with \[limits\] max_frames"
check "4 --size overflow" expect_code 2 "$formsim" run "$case1" --out "$work/x" --frames "$work/F" --size 99999999999x720
check "4 a million robots" expect_code 2 "$formsim" validate "$grid" --set team.count=1000000 --set formation.shape=line
check "4 robots limit named" has "1000000 robots, above the limit of 20000; raise it with \[limits\] max_robots"
check "4 complete graph of 20000" expect_code 2 "$formsim" validate "$grid" --set team.count=20000 --set formation.shape=line --set estimation.graph.topology=complete
check "4 edges limit named" has "max_edges"
check "4 record_every" expect_code 2 "$formsim" validate "$case1" --set output.record_every=2000000000
printf '[sweep]\nscenario = "%s"\n[[axes]]\nname = "g"\nkey = "estimation.gamma"\nvalues = { from = 1, to = 2, steps = 1000 }\n[[axes]]\nname = "a"\nkey = "control.alpha"\nvalues = { from = 1, to = 2, steps = 1000 }\n' "$case1" >"$work/big.sweep.toml"
check "4 sweep of 1e6 points" expect_code 2 "$formsim" sweep "$work/big.sweep.toml" --out "$work/sw"
check "4 sweep limit named" has "raise it with \[sweep\] max_points"
# SIGTERM while a 10,000-robot team loads: exit 130, nothing written.
"$formsim" run "$project/bench/grid10k.toml" --out "$work/big" --quiet >"$work/out" 2>"$work/err" & pid=$!
catches_term $pid; kill -TERM $pid; wait $pid; code=$?
check "4 SIGTERM during a 10k load exits 130 (got $code)" test $code -eq 130
check "4 SIGTERM left no outputs" test -z "$(ls -A "$work/big" 2>/dev/null)"
# A write that fails mid-run (a file-size limit, as a full disk) stops it, exit 1.
check "4 write failure stops the run" expect_code 1 bash -c "ulimit -f 64; exec \"$formsim\" run \"$grid\" --out \"$work/full\" --quiet"
check "4 write failure said" has "failed: File too large"
check "4 write failure left nothing" test -z "$(ls -A "$work/full")"
if unshare -m true 2>/dev/null; then
  mkdir -p "$work/tmpfs"
  check "4 no room: refused" expect_code 2 unshare -m bash -c "mount -t tmpfs -o size=512k tmpfs \"$work/tmpfs\" && exec \"$formsim\" run \"$grid\" --out \"$work/tmpfs/run\""
  check "4 no room: said" has "the outputs need about .* MB and the file system of .* has 1 MB free"
  # Paper case 1 writes 2.16 MB: a 2 MB disk is refused by the estimate, leaving nothing.
  check "4 2 MB for 2.16 MB: refused" expect_code 2 unshare -m bash -c "mount -t tmpfs -o size=2m tmpfs \"$work/tmpfs\" && exec \"$formsim\" run \"$case1\" --out \"$work/tmpfs/o\""
  check "4 2 MB for 2.16 MB: said" has "the outputs need about"
  # Room for the estimate at the start; once the run has begun writing (its output folder
  # has a file), another writer fills the disk. Waiting for the file, not for a fixed time,
  # keeps this right on a slow machine and under the sanitizers.
  filler="for i in \$(seq 600); do [ -n \"\$(ls -A \"$work/tmpfs/run\" 2>/dev/null)\" ] && break; sleep 0.05; done; cat /dev/zero >\"$work/tmpfs/fill\" 2>/dev/null"
  check "4 ENOSPC mid-run: exit 1" expect_code 1 unshare -m bash -c "mount -t tmpfs -o size=32m tmpfs \"$work/tmpfs\" && { ($filler) & exec \"$formsim\" run \"$grid\" --duration 300 --set output.record_every=10 --out \"$work/tmpfs/run\" --quiet; }"
  check "4 ENOSPC said" has "No space left on device"
else
  echo "  (no mount namespace here: the full-disk checks ran with ulimit -f only)"
fi

# 5. Special files.
check "5 /dev/zero" expect_code 2 timeout 10 "$formsim" validate /dev/zero
check "5 /dev/zero said" has "is a character device, not a regular file"
check "5 /dev/urandom" expect_code 2 timeout 10 "$formsim" validate /dev/urandom
mkfifo "$work/fifo"
check "5 FIFO without writer" expect_code 2 timeout 10 "$formsim" validate "$work/fifo"
check "5 /proc/self/mem" expect_code 2 "$formsim" validate /proc/self/mem
check "5 read error said" has "cannot read it: Input/output error"
head -c 9000000 /dev/zero | tr '\0' '#' >"$work/huge.toml"
check "5 9 MB file" expect_code 2 "$formsim" validate "$work/huge.toml"
check "5 size cap said" has "larger than the 8 MiB"

# 6. Names: one safe path component, printed safely.
mkdir -p "$work/cwd/a/b"
sed '0,/^name = .*/s//name = "..\/..\/escaped"/' "$case1" >"$work/cwd/a/b/esc.toml"
check "6 run without --out" expect_code 0 bash -c "cd \"$work/cwd/a/b\" && exec \"$formsim\" run esc.toml --quiet"
check "6 stayed under runs/" test -s "$work/cwd/a/b/runs/_._.._escaped/summary.json"
check "6 nothing outside" test ! -e "$work/cwd/escaped" -a ! -e "$work/cwd/a/escaped"
sed '0,/^name = .*/s//name = "\/tmp\/formsim-abs-escape"/' "$case1" >"$work/abs.toml"
check "6 check --out" expect_code 0 "$formsim" check "$work/abs.toml" --out "$work/chk" --quiet
check "6 check stayed under --out" test -d "$work/chk/_tmp_formsim-abs-escape" -a ! -e /tmp/formsim-abs-escape
sed '0,/^name = .*/s//name = "\\u001b[2Jx"/' "$case1" >"$work/esc-name.toml"
check "6 escape in a name refused" expect_code 2 "$formsim" run "$work/esc-name.toml" --out "$work/x"
check "6 control characters said" has "must not contain control characters, got U+001B"
check "6 nothing raw printed" no_raw_escape
printf '[simulation]\n"\\u001b[31mred" = 1\n' >"$work/esc-key.toml"
check "6 escape in a key" expect_code 2 "$formsim" validate "$work/esc-key.toml"
check "6 key printed escaped" no_raw_escape
check "6 escape in --out" expect_code 0 "$formsim" run "$case1" --duration 0.2 --out "$work/esc$(printf '\033')[31m"
check "6 --out printed escaped" no_raw_escape

# 7. Temporary files never follow a planted symlink.
mkdir -p "$work/sym"
echo precious >"$work/target"
for name in .summary.json.partial .timeseries.csv.partial .events.jsonl.partial; do ln -sf "$work/target" "$work/sym/$name"; done
check "7 run with planted links" expect_code 0 "$formsim" run "$case1" --out "$work/sym" --quiet
check "7 link target untouched" test "$(cat "$work/target")" = precious
check "7 summary.json is a file" test -f "$work/sym/summary.json" -a ! -L "$work/sym/summary.json"
check "7 planted links removed, and said" has "removed .*/sym/.summary.json.partial"
mkdir -p "$work/vid"
ln -sf "$work/target" "$work/vid/run.partial.mp4"
check "7 video with a planted link" expect_code 0 "$formsim" run "$case1" --duration 1 --out "$work/vid" --video "$work/vid/run.mp4" --size 64x64 --quiet
check "7 video link target untouched" test "$(cat "$work/target")" = precious
check "7 video written" test -s "$work/vid/run.mp4" -a ! -L "$work/vid/run.mp4"
check "7 --video=-y.mp4" expect_code 0 bash -c "cd \"$work/vid\" && exec \"$formsim\" run \"$case1\" --duration 1 --out o --video=-y.mp4 --size 64x64 --quiet"
check "7 -y.mp4 is a file" test -s "$work/vid/-y.mp4"

# 9. Stale partials of killed runs are removed, and said so; a live run's are not.
mkdir -p "$work/stale/frames.partial-AbC123" "$work/live"
touch "$work/stale/.timeseries.csv.partial-XyZ789" "$work/stale/.run.partial-Qq1234.mp4"
check "9 run into stale partials" expect_code 0 "$formsim" run "$case1" --duration 1 --out "$work/stale" --frames "$work/stale/frames" --video "$work/stale/run.mp4" --size 64x64 --quiet
check "9 stale removed" test -z "$(ls -A "$work/stale" | grep partial)"
check "9 removal said" has "removed .*frames.partial-AbC123, left by a run that was killed"
# check --out removes them from each run's folder too.
mkdir -p "$work/checked/paper-case1/seed-1"
touch "$work/checked/paper-case1/seed-1/.summary.json.partial-Kk9876"
check "9 check into stale partials" expect_code 0 "$formsim" check "$case1" --seeds 1..1 --out "$work/checked"
check "9 check removed them" test -z "$(ls -A "$work/checked/paper-case1/seed-1" | grep partial)"
check "9 check said" has "formsim check: removed .*seed-1/.summary.json.partial-Kk9876, left by a run that was killed"
touch "$work/live/.events.jsonl.partial-LiVe12"
# The holder keeps the lock until the check writes a line to its FIFO: it blocks reading it,
# and says it holds the lock by its marker file.
mkfifo "$work/live-release"
flock "$work/live/.events.jsonl.partial-LiVe12" bash -c 'touch "$1"; read -r _ <"$2"' _ "$work/live-held" "$work/live-release" & holder=$!
check "9 live partial locked" wait_for 30 test -e "$work/live-held"
check "9 run beside a live run" expect_code 0 "$formsim" run "$case1" --duration 1 --out "$work/live" --quiet
check "9 live partial kept" test -e "$work/live/.events.jsonl.partial-LiVe12"
timeout 30 bash -c 'echo release >"$1"' _ "$work/live-release"; wait $holder 2>/dev/null  # bounded: a dead holder reads nothing
check "9 earlier outputs" expect_code 0 "$formsim" run "$case1" --out "$work/other" --quiet
"$formsim" run "$grid" --duration 600 --set limits.max_steps=100000000 --out "$work/other" >"$work/out" 2>"$work/err" & pid=$!
# The interruption has to come once the run is under way, so wait for its first partial
# output (loading 100 robots under the sanitizers takes up to 0.6 s), not for a fixed time.
partial_started() { compgen -G "$work/other/.timeseries.csv.partial-*" >/dev/null; }
check "9 run under way" wait_for 60 partial_started
kill -INT $pid; wait $pid; code=$?
check "9 interrupted: 130 (got $code)" test $code -eq 130
check "9 interrupted: truthful" has "this run wrote nothing; .*other still holds the outputs of an earlier run"
check "9 interrupted: earlier outputs kept" grep -q paper-case1 "$work/other/summary.json"

# 10. Shapes that drive toml++'s recursion are refused before it parses them, located;
# an include graph is read once a file, within a count and a size.
python3 -c "import sys; open(sys.argv[1], 'w').write('.'.join(['a'] * 50000) + ' = 1\n')" "$work/dotted.toml"
python3 -c "import sys; open(sys.argv[1], 'w').write('x = ' + '[' * 20000 + ']' * 20000 + '\n')" "$work/nested.toml"
for cmd in validate run graph check; do
  check "10 dotted key: $cmd refuses" expect_code 2 "$formsim" $cmd "$work/dotted.toml"
  check "10 dotted key: $cmd says where" has "dotted.toml:1:.*a dotted key of more than 64 parts"
done
check "10 nesting refused" expect_code 2 "$formsim" validate "$work/nested.toml"
check "10 nesting said" has "nested.toml:1:.*nested deeper than 32"
check "10 dotted --set key" expect_code 2 "$formsim" validate "$case1" --set "$(printf 'a.%.0s' $(seq 100))a=1"
check "10 dotted --set key said" has "a key path of 101 parts"
mkdir -p "$work/fan"
for i in 1 2 3 4 5 6; do
  { [ $i -lt 6 ] && { printf 'include = ['; for _ in $(seq 30); do printf '"p%d.toml", ' $((i + 1)); done; printf ']\n'; }
    printf '[profile]\nname = "p%d"\n[world]\nfloor_friction = 0.%d\n' $i $i; } >"$work/fan/p$i.toml"
done
sed "1i include = \"p1.toml\"" "$case1" >"$work/fan/scenario.toml"
check "10 include fan-out loads once a file" expect_code 0 timeout 60 "$formsim" validate "$work/fan/scenario.toml"
for i in $(seq 70); do printf '[profile]\nname = "q%d"\n' $i >"$work/fan/q$i.toml"; done
{ printf 'include = ['; for i in $(seq 70); do printf '"q%d.toml", ' $i; done; printf ']\n'; cat "$case1"; } >"$work/fan/many.toml"
check "10 70 profiles refused" expect_code 2 "$formsim" validate "$work/fan/many.toml"
check "10 70 profiles said" has "many.toml:1:.*more than 64 profiles in all"

# 11. Times beyond any run are refused, located; sample counts saturate, never wrap.
for set in 'faults.0.at=4.6e17' 'faults.0.duration=1e18' 'faults.0.at={uniform=[0,1e300]}'; do
  check "11 refused: $set" expect_code 2 "$formsim" validate "$partition" --set "$set"
  check "11 said: $set" has "must be .*1000000000"
done

# 12. A stop is seen between physics steps, not only between samples: one sample of
# 1e6 physics steps of 100 robots takes far longer than the stop may.
"$formsim" run "$grid" --set simulation.physics_step=0.0001 --set simulation.controller_period=100 --duration 200 \
  --out "$work/long" >"$work/out" 2>"$work/err" & pid=$!
long_started() { compgen -G "$work/long/.timeseries.csv.partial-*" >/dev/null; }
check "12 long sample under way" wait_for 60 long_started
kill -INT $pid
exited() { ! kill -0 "$1" 2>/dev/null; }
check "12 stopped mid-sample (within 5 s; the sample takes 17 s)" wait_for 5 exited $pid
kill -KILL $pid 2>/dev/null; wait $pid; code=$?
check "12 interrupted: 130 (got $code)" test $code -eq 130
check "12 nothing left" test -z "$(ls -A "$work/long" 2>/dev/null)"

# 13. Outputs never destroy an input, another output, or what formsim did not write.
mkdir -p "$work/keep/src"
echo source >"$work/keep/src/main.cpp"
cp "$case1" "$work/keep/in.toml"
check "13 frames over a folder formsim did not write" expect_code 2 "$formsim" run "$case1" --duration 0.2 --out "$work/keep/o" --frames "$work/keep/src" --overwrite
check "13 its files kept" test -f "$work/keep/src/main.cpp"
check "13 said" has "is not a frames folder formsim wrote"
check "13 video over the scenario" expect_code 2 "$formsim" run "$work/keep/in.toml" --duration 0.2 --out "$work/keep/o" --video "$work/keep/in.toml" --overwrite
check "13 scenario kept" cmp -s "$case1" "$work/keep/in.toml"
check "13 said input" has "an input of the run"
echo "my notes" >"$work/keep/notes.mp4"
check "13 video over a file formsim did not write" expect_code 2 "$formsim" run "$case1" --duration 0.2 --out "$work/keep/o" --video "$work/keep/notes.mp4" --overwrite
check "13 that file kept" test "$(cat "$work/keep/notes.mp4")" = "my notes"
check "13 said not ours" has "is not a file formsim wrote (no ftyp header)"
check "13 video formsim wrote: replaced" expect_code 0 "$formsim" run "$case1" --duration 1 --out "$work/vid" --video "$work/vid/run.mp4" --size 64x64 --overwrite --quiet
check "13 frames = --out's parent" expect_code 2 "$formsim" run "$case1" --duration 0.2 --out "$work/keep/o" --frames "$work/keep"
check "13 --out at a file: exit 2" expect_code 2 "$formsim" run "$case1" --duration 0.2 --out "$work/keep/src/main.cpp"
check "13 --out at a file: kept" test "$(cat "$work/keep/src/main.cpp")" = source
if mknod "$work/keep/null.png" c 1 3 2>/dev/null && mknod "$work/keep/null.xml" c 1 3 2>/dev/null; then
  "$formsim" run "$case1" --duration 1 --out "$work/keep/run" --quiet
  "$formsim" plot "$work/keep/run" --out "$work/keep/null.png" >"$work/out" 2>"$work/err"
  check "13 plot --out a device: said" has "is a character device, not a regular file"
  check "13 plot --out a device: kept" test -c "$work/keep/null.png"
  "$formsim" check "$case1" --seeds 1..1 --junit "$work/keep/null.xml" >"$work/out" 2>"$work/err"
  check "13 check --junit a device: kept" test -c "$work/keep/null.xml"
else
  echo "  (mknod is not allowed here: the device-node checks did not run)"
fi
# The figure's temporary name was the output's name and the pid: links planted at the
# next few hundred pids' names must all be left as they are.
"$formsim" run "$case1" --duration 1 --out "$work/keep/run2" --quiet
echo precious >"$work/keep/target"
next=$(sh -c 'echo $$')
for p in $(seq "$next" $((next + 300))); do ln -s "$work/keep/target" "$work/keep/fig.png.partial-$p.png"; done
check "13 plot beside planted links" expect_code 0 "$formsim" plot "$work/keep/run2" --out "$work/keep/fig.png"
check "13 link target untouched" test "$(cat "$work/keep/target")" = precious
check "13 figure is a file" test -f "$work/keep/fig.png" -a ! -L "$work/keep/fig.png"

finish
