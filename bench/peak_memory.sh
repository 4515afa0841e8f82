#!/usr/bin/env bash
# Peak memory (maximum resident set size) and speed of a 10,000-robot run with decimated
# recording, outputs included: bench/grid10k.toml through `formsim run`, measured by GNU
# time. Target: under 200 MB.
#   bench/peak_memory.sh [FORMSIM] [extra formsim run arguments...]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
formsim="${1:-$here/../build/app/formsim}"
shift || true
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
/usr/bin/time -f "%M %e" -o "$out/time" "$formsim" run "$here/grid10k.toml" --out "$out/run" --quiet "$@"
read -r peak_kb wall < "$out/time"
robots=$(grep -o '"robots": [0-9]*' "$out/run/summary.json" | grep -o '[0-9]*$')
realtime=$(grep -o '"realtime_factor": [0-9.e+-]*' "$out/run/summary.json" | grep -o '[0-9.e+-]*$')
csv_mb=$(du -m "$out/run/timeseries.csv" | cut -f1)
awk -v r="$robots" -v kb="$peak_kb" -v w="$wall" -v f="$realtime" -v c="$csv_mb" \
  'BEGIN { printf "robots %s, peak RSS %.1f MB, wall %s s (%.2fx real time), timeseries.csv %s MB\n", r, kb / 1024, w, f, c }'
