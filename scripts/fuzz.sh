#!/usr/bin/env bash
# Fuzz the input parsers with libFuzzer (clang-14, ASan + UBSan): the experiment loader, the sweep-file reader, the
# robot-model parser and the trajectory.csv reader of `polyform compare`.
#
#   scripts/fuzz.sh [SECONDS] [HARNESS...]     default: 600 s each, all three harnesses
#   FUZZ_RUNS=1000000 scripts/fuzz.sh 0        a number of executions instead of a time
#
# Builds into build-fuzz/. Each harness starts from its seed corpus (configs/, assets/robots/,
# fuzz/corpus/<name>/) and keeps what it finds in build-fuzz/corpus/<name>/. A crash leaves
# crash-* / leak-* / timeout-* files in build-fuzz/findings/<name>/: copy the input into
# fuzz/corpus/<name>/ once fixed, and the FuzzCorpus.<name> ctest replays it from then on.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -eq 0 ] && harnesses=(experiment robot_model trajectory_csv sweep_file)

if ! command -v clang++-14 >/dev/null; then
  echo "fuzz.sh: clang++-14 not found; run scripts/install-deps.sh (it installs clang-14 and libFuzzer)" >&2
  exit 2
fi
cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++-14 -DPOLYFORM_FUZZ=ON \
  -DPOLYFORM_BUILD_BENCH=OFF >/dev/null
targets=()
for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
cmake --build build-fuzz -j2 --target "${targets[@]}"

declare -A seeds=([experiment]="configs" [robot_model]="assets/robots" [trajectory_csv]="" [sweep_file]="configs/sweeps")
status=0
for h in "${harnesses[@]}"; do
  corpus=build-fuzz/corpus/$h
  findings=build-fuzz/findings/$h
  mkdir -p "$corpus" "$findings"
  dirs=("$corpus" "fuzz/corpus/$h")
  [ -n "${seeds[$h]}" ] && dirs+=("${seeds[$h]}")
  limit=(-max_total_time="$seconds")
  [ -n "${FUZZ_RUNS:-}" ] && limit=(-runs="$FUZZ_RUNS")
  echo "== fuzz_$h: ${limit[*]}"
  # -rss_limit_mb: a loader given 100,000 robots legitimately uses a few hundred MB.
  if ! build-fuzz/fuzz/fuzz_"$h" "${limit[@]}" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
      -artifact_prefix="$findings/" "${dirs[@]}" 2>&1 | tee "build-fuzz/fuzz_$h.log" | grep -E "^(#[0-9]+ +(DONE|pulse)|stat::|==|SUMMARY|INFO: (Running|Loaded))"; then
    :
  fi
  if ls "$findings"/* >/dev/null 2>&1; then
    echo "fuzz_$h: FOUND $(ls "$findings" | wc -l) input(s) in $findings" >&2
    status=1
  fi
done
exit $status
