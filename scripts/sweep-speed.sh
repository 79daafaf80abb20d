#!/usr/bin/env bash
# The sweep machinery's speed (docs/sweeps.md, "Speed"): 100 point-mass runs of
# CONFIG (150 s each) as 100 `polyform run` commands one after another, as
# `polyform sweep --jobs 1` and as `polyform sweep --jobs 2`; the fastest of REPEATS repetitions
# (the least disturbed by anything else on the machine), and the medians.
# Usage: scripts/sweep-speed.sh [BUILD_DIR] [REPEATS] [CONFIG]
#        (default: build, 3, configs/hexagon.json)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
polyform="$root/${1:-build}/polyform"
repeats=${2:-3}
config=${3:-configs/hexagon.json}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/speed.json" <<JSON
{ "name": "speed", "base": "$root/$config",
  "overrides": { "/sim/model": "point-mass" }, "seeds": { "from": 1, "to": 100 } }
JSON
now() { date +%s.%N; }
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
fastest() { sort -g | head -1; }
: > "$work/t-loop"; : > "$work/t-j1"; : > "$work/t-j2"; : > "$work/t-runs"; : > "$work/t-over"
load0=$(cut -d' ' -f1-3 /proc/loadavg)
for ((r = 0; r < repeats; r++)); do
  t0=$(now)
  for s in $(seq 1 100); do
    "$polyform" run "$config" --model point-mass --no-render --seed "$s" --quiet --out "$work/runs-loop/$s"
  done
  t1=$(now)
  "$polyform" sweep "$work/speed.json" --out "$work/j1-$r" --jobs 1 --quiet
  t2=$(now)
  "$polyform" sweep "$work/speed.json" --out "$work/j2-$r" --jobs 2 --quiet
  t3=$(now)
  cmp "$work/j1-$r/summary.csv" "$work/j2-$r/summary.csv"
  echo "$t1 - $t0" | bc -l >> "$work/t-loop"
  echo "$t2 - $t1" | bc -l >> "$work/t-j1"
  echo "$t3 - $t2" | bc -l >> "$work/t-j2"
  # What the runs themselves took (run_experiment's wall_time_s), in the --jobs 1 sweep.
  runs_r=$(awk -F, 'NR > 1 { s += $3 } END { print s }' "$work/j1-$r/timings.csv")
  echo "$runs_r" >> "$work/t-runs"
  echo "$t2 - $t1 - $runs_r" | bc -l >> "$work/t-over"
  rm -rf "$work/runs-loop" "$work/j1-$r" "$work/j2-$r"
done
report() {
  local pick=$1
  loop=$($pick < "$work/t-loop"); j1=$($pick < "$work/t-j1"); j2=$($pick < "$work/t-j2"); runs=$($pick < "$work/t-runs"); over=$($pick < "$work/t-over")
  echo "== $pick of $repeats (load average before: $load0, after: $(cut -d' ' -f1-3 /proc/loadavg))"
  awk -v loop="$loop" -v j1="$j1" -v j2="$j2" -v runs="$runs" -v over="$over" 'BEGIN {
    printf "100 runs one after another (polyform run): %.2f s\n", loop
    printf "polyform sweep --jobs 1:                    %.2f s\n", j1
    printf "polyform sweep --jobs 2:                    %.2f s\n", j2
    printf "sum of the runs'"'"' own wall_time_s:            %.2f s\n", runs
    printf "ratio jobs 2 / (jobs 1 / 2):                      %.3f (target <= 1.3)\n", j2 / (j1 / 2)
    printf "ratio jobs 2 / (polyform run loop / 2):           %.3f\n", j2 / (loop / 2)
    printf "machinery per run, (jobs 1 - sum of wall_time_s) / 100: %.1f ms (target < 20)\n", over * 10
    printf "polyform run per run outside the simulation, (loop - sum) / 100: %.1f ms\n", (loop - runs) * 10
  }'
}
report fastest
report median
