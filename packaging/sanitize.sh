#!/usr/bin/env bash
# The whole CTest suite under AddressSanitizer + UndefinedBehaviorSanitizer (build-asan/), then
# the threaded tests (pipeline, cancellation, request model, the window and its controller) under
# ThreadSanitizer (build-tsan/). Usage: packaging/sanitize.sh [asan|tsan|all]   (default all)
# Suppressions, each with its reason, are in packaging/sanitizers/. Prints one summary line per
# run; exits non-zero on any report.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$here")"
what="${1:-all}"
"$here/install-deps.sh" --test
sup="$here/sanitizers"
jobs="$(nproc)"
# ccache: a rebuild after a fix recompiles only what changed (the sanitizer flags are part of
# ccache's key, so these objects never mix with the normal build's).
launch=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)

run_suite() { # build dir, ctest args...
  local dir="$1"; shift
  (cd "$dir" && rm -rf tests/cache && xvfb-run -a -s "-screen 0 1920x1080x24" ctest --output-on-failure -j"$jobs" "$@")
}

if [ "$what" = asan ] || [ "$what" = all ]; then
  start=$(date +%s)
  flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
  cmake -S "$top" -B "$top/build-asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launch[@]}" \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
  cmake --build "$top/build-asan" -j"$jobs" >"$top/build-asan/build.log"
  built=$(date +%s)
  # Mesa's GL driver (swrast_dri.so, llvmpipe) is dlopen'd by libGLX_mesa and unloaded again
  # before LeakSanitizer's check at exit, so its process-lifetime allocations (two of 56 bytes)
  # come out as leaks from "<unknown module>" that no suppression can name (test_perspective and
  # `sarsnap-cli render`). Preloading it keeps it mapped to the end, so the leaks are attributed
  # to it and lsan.supp's swrast_dri.so entry applies; verify_asan_link_order=0 because the
  # preload comes before the ASan runtime in the load order (ASan still interposes malloc: the
  # driver defines none).
  dri=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
  [ -e "$dri" ] && export LD_PRELOAD="$dri"
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:verify_asan_link_order=0"
  export LSAN_OPTIONS="suppressions=$sup/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$sup/ubsan.supp"
  # Latency bounds in tests (cancellation within 100 ms) scale with the sanitizers' slowdown.
  export SARSNAP_TIME_SCALE=5
  # The random-request soak: 1,000 a scene under ASan (Qt Test's five-minute watchdog: 10,000 in
  # all are far beyond it at ASan's speed, and 2,000 a scene can take four minutes for one scene
  # on two loaded cores).
  export SARSNAP_SOAK_REQUESTS=1000
  # The GUI soak: 200 cycles (1,000 at ASan's speed exceed CTest's ten minutes a test).
  export SARSNAP_SOAK_CYCLES=200
  run_suite "$top/build-asan"
  echo "sanitize: ASan+UBSan suite clean (build $((built - start)) s, tests $(( $(date +%s) - built )) s)"
  unset ASAN_OPTIONS LSAN_OPTIONS UBSAN_OPTIONS SARSNAP_SOAK_REQUESTS SARSNAP_SOAK_CYCLES LD_PRELOAD
fi

if [ "$what" = tsan ] || [ "$what" = all ]; then
  start=$(date +%s)
  flags="-fsanitize=thread -fno-omit-frame-pointer -g -O1"
  cmake -S "$top" -B "$top/build-tsan" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${launch[@]}" \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
  cmake --build "$top/build-tsan" -j"$jobs" --target test_pipeline test_cancellation test_requestmodel test_mainwindow test_soak_gui test_session_restore test_support sarsnap-cli >"$top/build-tsan/build.log"
  built=$(date +%s)
  # OpenCV's parallel_for_ runs on TBB, which is not instrumented: TSan cannot see its
  # happens-before edges and reports every loop body. Under TSan the loops run on the calling
  # thread (OPENCV_FOR_THREADS_NUM=1; Debian's OpenCV ignores the variable with TBB, so our
  # programs and test executables apply it at start: base/OpenCvThreads.h, and test_support
  # checks that they do); our own threads (the snapshot worker against the GUI thread,
  # cancellation and progress atomics, the scene loader, loop bodies included) are what this
  # run checks.
  # The controller: test_mainwindow (snapshots off the GUI thread, cancel, a second request
  # cancelling the first) and, under load, the GUI soak (100 cycles of request, cancel, re-run
  # and scene open against the GUI thread). The pipeline: test_pipeline (its stage cache); its
  # one-thread-against-two comparisons keep one thread here (tests/TestSupport.h,
  # openCvLoopThreads: TBB would be back otherwise).
  # The cancellation test at 1024 instead of 4096: at TSan's speed the 4096 reference's plan
  # views (4096 and the 8192 supersampled pass, over 3 GB of layers and four times that in shadow
  # memory) outlast Qt Test's five minutes a test function before any stop is asked.
  export OPENCV_FOR_THREADS_NUM=1 SARSNAP_TIME_SCALE=10 SARSNAP_SOAK_CYCLES=100 SARSNAP_CANCEL_GRID=1024
  # Qt Test's own watchdog knob: in Qt 6.4 its five minutes run out for the whole executable,
  # not for one function, and test_mainwindow under TSan takes longer than that. 570 s stays
  # inside CTest's 600 s a test.
  export QTEST_FUNCTION_TIMEOUT=570000
  # die_after_fork=0: the session-restore test starts child processes (QProcess forks a
  # multi-threaded parent, then execs at once), which TSan refuses by default though the child
  # runs no code of ours before exec.
  # ignore_noninstrumented_modules=1: Qt, Mesa and GDAL are not instrumented, so TSan sees only
  # their calls to malloc/free/memcpy, never their atomics or futexes, and every hand-off between
  # Qt's own pool threads (Qt 6.4 fills and scales large images on QThreadPool) looks like a
  # race. Those reports match the Qt suppressions, but each first costs TSan a search of every
  # earlier racy address, enough to push the GUI soak past Qt Test's five minutes. Nothing checkable is lost: a race inside an uninstrumented library could only
  # be reported through those same interceptors, and its stack would match the suppressions.
  export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:die_after_fork=0:ignore_noninstrumented_modules=1:print_suppressions=1:suppressions=$sup/tsan.supp"
  run_suite "$top/build-tsan" -R '^(test_pipeline|test_cancellation|test_requestmodel|test_mainwindow|test_soak_gui|test_session_restore|test_support)$'
  echo "sanitize: TSan run clean (build $((built - start)) s, tests $(( $(date +%s) - built )) s)"
fi
