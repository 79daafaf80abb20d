#!/usr/bin/env bash
# The test suite under sanitizers (issue 11), as CI runs it after the README's test command:
#   1. everything under ASan + UBSan (any undefined behaviour or leak in our code fails its test;
#      OSMesa's and llvmpipe's own allocations are suppressed by scripts/lsan.supp);
#   2. the render tests (frame pipeline threads, PNG writers, ffmpeg feeder), the physics
#      worker pool's, and the loop's work shared over the world's threads (ThreadedLoop: a step
#      of 300 robots, their control and the law) under TSan.
# Builds into build-asan/ and build-tsan/, at -O2 with line tables only (-g1: the sanitizers'
# reports name files, lines and functions; full debug info made a file compile 1.3x longer).
#   scripts/sanitizers.sh [address|thread]...   (default: both)
set -euo pipefail
cd "$(dirname "$0")/.."
modes=("$@")
[ ${#modes[@]} -eq 0 ] && modes=(address thread)
supp="$PWD/scripts/lsan.supp"
flags="-O2 -g1 -DNDEBUG"
for mode in "${modes[@]}"; do
  case $mode in
    address)
      cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOLYFORM_SANITIZE=address \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DPOLYFORM_BUILD_BENCH=OFF >/dev/null
      cmake --build build-asan -j2
      # Python modules cannot load an ASan runtime into python3: those tests run in the normal build.
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      LSAN_OPTIONS=suppressions=$supp:print_suppressions=0 \
        ctest --test-dir build-asan --output-on-failure -j2 -LE python
      ;;
    thread)
      cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPOLYFORM_SANITIZE=thread \
        -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DPOLYFORM_BUILD_BENCH=OFF >/dev/null
      cmake --build build-tsan -j2 --target test_render test_physics test_models
      TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp \
        ctest --test-dir build-tsan --output-on-failure -j2 -L render
      TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/scripts/tsan.supp \
        ctest --test-dir build-tsan --output-on-failure -j2 -R 'WorkerPool|ThreadedLoop'
      ;;
    *) echo "sanitizers.sh: expected address or thread, got $mode" >&2; exit 2 ;;
  esac
done
