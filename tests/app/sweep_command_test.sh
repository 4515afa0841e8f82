#!/usr/bin/env bash
# formsim sweep: a shipped sweep end to end, resuming (also after a torn last line),
# shards run by GNU parallel and merged, and bad input.
# Usage: sweep_command_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
source "$(dirname "$0")/check_lib.sh"
rows() { echo $(($(wc -l <"$1") - 1)); }
sweep=$project/scenarios/sweeps/loss_delay.sweep.toml

check "sweep --help" expect_code 0 "$formsim" sweep --help
check "run the loss x delay sweep" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2
check "one line per run" test "$(grep -c '^\[[0-9]*/40\] loss=' "$work/out")" -eq 40
check "40 rows" test "$(rows "$work/full/results.csv")" -eq 40
check "header" grep -q '^index,point,loss,delay,seed,completed,passed,digest,formation_error_m_mean,' "$work/full/results.csv"
check "expectation columns" grep -q 'expect.estimation error < 2 cm after 8 s.passed,expect.estimation error < 2 cm after 8 s.margin' "$work/full/results.csv"
check "sweep.json" grep -q '"points": 40' "$work/full/sweep.json"
if grep -q "map skipped" "$work/out"; then
  echo "note: $(grep 'map skipped' "$work/out")"
else
  check "map png" test "$(head -c 8 "$work/full/robustness_map.png" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a"
fi

check "rerun resumes" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2
check "nothing rerun" grep -q "40 points, 40 already done, 0 run now" "$work/out"
check "still 40 rows" test "$(rows "$work/full/results.csv")" -eq 40

# An append torn by an interruption: the rerun drops the partial line and redoes that run.
cp "$work/full/results.csv" "$work/before.csv"
size=$(wc -c <"$work/full/results.csv")
truncate -s $((size - 20)) "$work/full/results.csv"
check "resume after a torn line" expect_code 0 "$formsim" sweep "$sweep" --out "$work/full" --jobs 2 --quiet
check "one run redone" grep -q "39 already done, 1 run now" "$work/out"
check "40 rows again" test "$(rows "$work/full/results.csv")" -eq 40
check "the same rows" cmp -s <(sort "$work/before.csv") <(sort "$work/full/results.csv")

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
