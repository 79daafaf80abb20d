#!/usr/bin/env bash
# The sweep machinery's speed (docs/sweeps.md, "Speed"): 100 point-mass runs of
# configs/hexagon.json (150 s each) as 100 `polyform run` commands one after another, as
# `polyform sweep --jobs 1` and as `polyform sweep --jobs 2`; medians of REPEATS repetitions.
# Usage: scripts/sweep-speed.sh [BUILD_DIR] [REPEATS]   (default: build, 3)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
polyform="$root/${1:-build}/polyform"
repeats=${2:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/speed.json" <<JSON
{ "name": "speed", "base": "$root/configs/hexagon.json",
  "overrides": { "/sim/model": "point-mass" }, "seeds": { "from": 1, "to": 100 } }
JSON
now() { date +%s.%N; }
median() { sort -g | awk '{ a[NR] = $1 } END { print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2 }'; }
: > "$work/t-loop"; : > "$work/t-j1"; : > "$work/t-j2"; : > "$work/t-runs"
for ((r = 0; r < repeats; r++)); do
  t0=$(now)
  for s in $(seq 1 100); do
    "$polyform" run configs/hexagon.json --model point-mass --no-render --seed "$s" --quiet --out "$work/runs-loop/$s"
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
  awk -F, 'NR > 1 { s += $3 } END { print s }' "$work/j1-$r/timings.csv" >> "$work/t-runs"
  rm -rf "$work/runs-loop" "$work/j1-$r" "$work/j2-$r"
done
loop=$(median < "$work/t-loop"); j1=$(median < "$work/t-j1"); j2=$(median < "$work/t-j2"); runs=$(median < "$work/t-runs")
awk -v loop="$loop" -v j1="$j1" -v j2="$j2" -v runs="$runs" 'BEGIN {
  printf "100 runs one after another (polyform run): %.2f s\n", loop
  printf "polyform sweep --jobs 1:                    %.2f s\n", j1
  printf "polyform sweep --jobs 2:                    %.2f s\n", j2
  printf "sum of the runs'"'"' own wall_time_s:            %.2f s\n", runs
  printf "ratio jobs 2 / (serial / 2), serial = polyform run loop: %.3f (target <= 1.3)\n", j2 / (loop / 2)
  printf "ratio jobs 2 / (serial / 2), serial = sweep --jobs 1:    %.3f\n", j2 / (j1 / 2)
  printf "machinery per run: (jobs 1 - sum of wall_time_s) / 100 = %.1f ms (target < 20)\n", (j1 - runs) * 10
  printf "polyform run per run, outside the simulation: (loop - sum) / 100 = %.1f ms\n", (loop - runs) * 10
}'
