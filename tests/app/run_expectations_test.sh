#!/usr/bin/env bash
# formsim run judges [[expect]]: exit 1 and the failed expectation named when one fails,
# 0 when all pass; summary.json lists every expectation with value, threshold and margin.
# Usage: run_expectations_test.sh FORMSIM PROJECT_DIR WORK_DIR
set -u
formsim=$1; project=$2; work=$3
source "$(dirname "$0")/check_lib.sh"
check "passing expectations exit 0" expect_code 0 "$formsim" run "$project/scenarios/paper/case1.toml" --out "$work/ok" --quiet
check "summary lists expectations" grep -q '"name": "formation error <= 1 cm after 10 s"' "$work/ok/summary.json"
check "summary has margins" grep -q '"margin": ' "$work/ok/summary.json"
check "a failing expectation exits 1" expect_code 1 "$formsim" run "$project/tests/data/expectations/lossy_pair.toml" --out "$work/fail" --quiet
check "the failure is named" grep -q "expectation failed: an impossible bound" "$work/err"
check "outputs are still written" test -s "$work/fail/summary.json"
check "summary says it failed" grep -q '"passed": false' "$work/fail/summary.json"
finish
