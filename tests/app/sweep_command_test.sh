#!/usr/bin/env bash
# formsim sweep: a shipped sweep end to end, its cell statistics and maps, resuming (also
# after a torn last line), a folder that belongs to one sweep and one writer, shards run by
# GNU parallel and merged, and bad input.
# Usage: sweep_command_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
source "$(dirname "$0")/check_lib.sh"
rows() { echo $(($(wc -l <"$1") - 1)); }
col() { head -1 "$1" | tr ',' '\n' | grep -nxF "$2" | cut -d: -f1; }  # col CSV NAME: its number
png() { test "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a"; }
e1="estimation error < 2 cm after 8 s"
sweep=$project/scenarios/sweeps/loss_delay.sweep.toml

check "sweep --help" expect_code 0 "$formsim" sweep --help
check "run the loss x delay sweep" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2
check "one line per run" test "$(grep -c '^\[[0-9]*/40\] loss=' "$work/out")" -eq 40
check "40 rows" test "$(rows "$work/full/results.csv")" -eq 40
check "header" grep -q '^index,point,loss,delay,seed,completed,passed,digest,formation_error_m_mean,' "$work/full/results.csv"
check "expectation columns" grep -qF "expect.$e1.passed,expect.$e1.value,expect.$e1.margin" "$work/full/results.csv"
check "sweep.json" grep -q '"points": 40' "$work/full/sweep.json"
check "the sweep's identity" grep -q '"id": "[0-9a-f]\{16\}"' "$work/full/sweep.json"
check "closing summary" grep -q "^sweep loss-x-delay: 40 of 40 points done (0 before this call, 40 now): " "$work/out"
if grep -q "map skipped" "$work/out"; then
  echo "note: $(grep 'map skipped' "$work/out")"
else
  check "map png" png "$work/full/robustness_map.png"
  check "worst-margin map png" png "$work/full/worst_margin_map.png"
fi

# Per cell (loss x delay, both seeds): the statistics of each expectation, in cells.csv
# and the closing summary; a cell's worst margin is the smallest of its runs' margins.
check "20 cells" test "$(rows "$work/full/cells.csv")" -eq 20
check "cell columns" grep -qF "loss,delay,runs,passed,failed_runs,expect.$e1.passed,expect.$e1.mean,expect.$e1.sd,expect.$e1.worst,expect.$e1.worst_margin," "$work/full/cells.csv"
margin=$(col "$work/full/results.csv" "expect.$e1.margin")
worst=$(awk -F, -v m="$margin" 'NR > 1 && $3 == "0.8" && $4 == "0.15" {print $m}' "$work/full/results.csv" | sort -g | head -1)
check "worst margin of a cell" test "$worst" = "$(awk -F, -v m="$(col "$work/full/cells.csv" "expect.$e1.worst_margin")" '$1 == "0.8" && $2 == "0.15" {print $m}' "$work/full/cells.csv")"
check "cell table in the summary" grep -q "^    0.8   0.15      2" "$work/out"

check "rerun resumes" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2
check "nothing rerun" grep -q "40 of 40 points done (40 before this call, 0 now)" "$work/out"
check "still 40 rows" test "$(rows "$work/full/results.csv")" -eq 40

# An append torn by an interruption: the rerun drops the partial line and redoes that run.
cp "$work/full/results.csv" "$work/before.csv"
size=$(wc -c <"$work/full/results.csv")
truncate -s $((size - 20)) "$work/full/results.csv"
check "resume after a torn line" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2 --quiet
check "one run redone" grep -q "40 of 40 points done (39 before this call, 1 now)" "$work/out"
# The closing summary counts every run of the sweep, not only this call's one.
passed=$(awk -F, -v p="$(col "$work/full/results.csv" passed)" 'NR > 1 && $p == 1' "$work/full/results.csv" | wc -l)
check "resumed summary counts all runs" grep -q "1 now): $passed passed, $((40 - passed)) missed an expectation, 0 failed to run" "$work/out"
check "40 rows again" test "$(rows "$work/full/results.csv")" -eq 40
check "the same rows" cmp -s <(sort "$work/before.csv") <(sort "$work/full/results.csv")

# A link planted at results.csv is refused, and what it points at is left as it was (a resume
# cuts a torn line and appends, which through the link would change that file).
mkdir -p "$work/linked"
cp "$work/full/sweep.json" "$work/linked/"
head -c $((size - 20)) "$work/before.csv" >"$work/precious.csv"
cp "$work/precious.csv" "$work/precious.orig"
ln -s "$work/precious.csv" "$work/linked/results.csv"
check "a link at results.csv refused" expect_code 2 "$formsim" sweep "$sweep" --out "$work/linked" --jobs 2 --quiet
check "a link at results.csv: said" grep -q "is a link or a special file, not results a sweep wrote" "$work/err"
check "its target untouched" cmp -s "$work/precious.csv" "$work/precious.orig"

# A folder holds one sweep: the same axes and seeds with another name and set are refused,
# and so is --set; nothing is written.
sed -e '0,/^name = .*/s//name = "another"/' -e "s|^scenario = .*|scenario = \"$project/scenarios/sweeps/two_leaders_comm.toml\"\nset = [\"control.k=0.4\"]|" \
  "$sweep" >"$work/another.sweep.toml"
check "another sweep's folder refused" expect_code 2 "$formsim" sweep "$work/another.sweep.toml" --out "$work/full" --quiet
check "says whose folder it is" grep -q "holds the results of another sweep (\"loss-x-delay\" from .*loss_delay.sweep.toml, id [0-9a-f]*); this one (\"another\", id [0-9a-f]*) differs in the overrides" "$work/err"
check "--set makes another sweep" expect_code 2 "$formsim" sweep "$sweep" --out "$work/full" --set simulation.duration=10
check "says --set differs" grep -q "differs in the overrides (\[sweep\] set and --set)" "$work/err"
check "results.csv unchanged" cmp -s <(sort "$work/before.csv") <(sort "$work/full/results.csv")

# One writer at a time: while another process holds the folder's lock, a sweep is refused.
( flock 9 && touch "$work/locked" && exec sleep 30 ) 9>"$work/full/.lock" &
holder=$!
for _ in $(seq 1 100); do [ -e "$work/locked" ] && break; sleep 0.05; done
check "a second writer refused" expect_code 2 "$formsim" sweep "$sweep" --out "$work/full" --quiet
check "says the folder is locked" grep -q "is being written by another formsim sweep" "$work/err"
kill "$holder"; wait "$holder" 2>/dev/null
# Two sweeps started at once into one folder: never a torn or doubled row.
"$formsim" sweep "$sweep" --out "$work/twice" --jobs 1 --quiet >/dev/null 2>"$work/twice-1.err" & first=$!
"$formsim" sweep "$sweep" --out "$work/twice" --jobs 1 --quiet >/dev/null 2>"$work/twice-2.err"; second=$?
wait "$first"; first=$?
check "two writers: one ran, the other was refused or found it done" test "$first,$second" = "0,2" -o "$first,$second" = "2,0" -o "$first,$second" = "0,0"
check "two writers: 40 distinct rows" test "$(tail -n +2 "$work/twice/results.csv" | cut -d, -f2 | sort -u | wc -l),$(rows "$work/twice/results.csv")" = "40,40"

# A point twice in results.csv (two writers, or an edit) is refused.
mkdir -p "$work/dup" && cp "$work/full/results.csv" "$work/full/sweep.json" "$work/dup/"
sed -n 2p "$work/dup/results.csv" >>"$work/dup/results.csv"
check "a duplicate row refused" expect_code 2 "$formsim" sweep "$sweep" --out "$work/dup" --quiet
check "says which point" grep -q "appears twice (rows 1 and 41)" "$work/err"

# Shards in parallel (GNU parallel, as on a workstation; docs/sweeps.md), then merged.
if command -v parallel >/dev/null; then
  parallel --will-cite --halt now,fail=1 "$formsim" sweep "$sweep" --out "$work/shard-{}" --shard {}/3 --jobs 1 --quiet \
    ::: 1 2 3 >"$work/parallel.log" 2>&1
  check "parallel shards" test $? -eq 0
else
  echo "note: GNU parallel not installed (scripts/install-deps.sh installs it); running the shards one by one"
  for k in 1 2 3; do "$formsim" sweep "$sweep" --out "$work/shard-$k" --shard $k/3 --jobs 1 --quiet >/dev/null; done
fi
check "shard sizes" test "$(rows "$work/shard-1/results.csv")" -eq 14 -a "$(rows "$work/shard-3/results.csv")" -eq 13
check "merge shards" expect_code 0 "$formsim" sweep --merge "$work/shard-1" "$work/shard-2" "$work/shard-3" --out "$work/merged"
check "merge says" grep -q "merged 3 folders: 40 of 40 points" "$work/out"
check "merge shows each shard's account" grep -q "shard-1: shard 1/3, 14 of 14 points; 1 call: 14 run" "$work/out"
check "merged cells" test "$(rows "$work/merged/cells.csv")" -eq 20
check "merge the full run" expect_code 0 "$formsim" sweep --merge "$work/full" --out "$work/full-merged"
check "shards = full run" cmp -s "$work/merged/results.csv" "$work/full-merged/results.csv"
check "merged in index order" test "$(cut -d, -f1 "$work/merged/results.csv" | tail -n +2 | tr '\n' ' ')" = "$(seq 0 39 | tr '\n' ' ')"
check "merge dedupes" expect_code 0 "$formsim" sweep --merge "$work/shard-2" "$work/shard-1" "$work/shard-2" "$work/shard-3" --out "$work/merged2"
check "dedupe keeps one row per point" cmp -s "$work/merged/results.csv" "$work/merged2/results.csv"
check "partial merge warns" expect_code 0 "$formsim" sweep --merge "$work/shard-1" --out "$work/part"
check "missing points said" grep -q "26 points have no result yet" "$work/err"

# The other shipped sweep, and bad input.
check "leader loss sweep" expect_code 0 "$formsim" sweep "$project/scenarios/sweeps/leader_loss.sweep.toml" --out "$work/ll" --quiet
check "30 rows" test "$(rows "$work/ll/results.csv")" -eq 30
check "other sweep will not merge" expect_code 2 "$formsim" sweep --merge "$work/full" "$work/ll" --out "$work/mixed"
check "says they differ" grep -q "holds another sweep (\"leader-loss-time-x-leaders\".*they differ in" "$work/err"
cp -r "$work/shard-1" "$work/shard-1-v9"
sed -i 's/"formsim_version": "[^"]*"/"formsim_version": "9.9.9"/' "$work/shard-1-v9/sweep.json"
check "another version will not merge" expect_code 2 "$formsim" sweep --merge "$work/shard-2" "$work/shard-1-v9" --out "$work/mixed"
check "says which versions" grep -q "shard-1-v9 was written by formsim 9.9.9 (Box2D .*): results of different versions are not merged" "$work/err"
check "a folder with a point twice will not merge" expect_code 2 "$formsim" sweep --merge "$work/dup" --out "$work/mixed"
check "bad --shard" expect_code 2 "$formsim" sweep "$sweep" --out "$work/x" --shard 4/3
cat >"$work/bad.sweep.toml" <<TOML
[sweep]
scenario = "$project/scenarios/sweeps/two_leaders_comm.toml"
[[axes]]
key = "faults.delay.delay"
values = [0.1, -1.0]
TOML
check "a value the scenario refuses" expect_code 2 "$formsim" sweep "$work/bad.sweep.toml" --out "$work/bad"
check "refusal at the axis' line" grep -q "bad.sweep.toml:3: error: axis faults.delay.delay" "$work/err"
check "no results for bad input" test ! -e "$work/bad/results.csv"
check "unknown key" expect_code 2 "$formsim" sweep <(printf '[sweep]\nscenario = "x.toml"\nseed = 1\n') --out "$work/y"

finish
