#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/FuzzTargets.cpp) with clang, AddressSanitizer and
# UBSan in build-fuzz/, and runs each for a share of SECONDS (default 60 in all), starting from
# its seed corpus under tests/fuzz/corpus/<target>/. Prints executions and coverage per target.
# A finding (crash, sanitizer report, unexpected exception, a run over 10 s) stops with the
# reproducer in build-fuzz/findings/<target>/; fix it, then keep the input in the corpus folder
# so the normal suite's test_fuzz_replay replays it for good.
# New interesting inputs go to build-fuzz/corpus/<target>/ (not the source tree). The seed is fixed
# (-seed=1), so a shorter run from a clean build-fuzz/ is a prefix of a longer one.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
top="$(dirname "$here")"
total="${1:-60}"
"$here/install-deps.sh" --test
build="$top/build-fuzz"
flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" -DSARSNAP_FUZZ=ON >/dev/null
targets=(request manifest mapping materials reflectivity radar_modes dem geojson osm)
cmake --build "$build" -j"$(nproc)" --target "${targets[@]/#/fuzz_}" >/dev/null
each=$(( total / ${#targets[@]} )); [ "$each" -lt 2 ] && each=2
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export SARSNAP_RESOURCES="$top/resources" GDAL_PAM_ENABLED=NO
printf '%-13s %10s %8s %8s %s\n' target execs cov features result
status=0
for t in "${targets[@]}"; do
  work="$build/corpus/$t"; findings="$build/findings/$t"; mkdir -p "$work" "$findings"
  log="$build/fuzz_$t.log"
  if "$build/tests/fuzz/fuzz_$t" -max_total_time="$each" -timeout=10 -rss_limit_mb=4096 -max_len=65536 \
       -seed=1 -artifact_prefix="$findings/" -print_final_stats=1 "$work" "$top/tests/fuzz/corpus/$t" >"$log" 2>&1; then
    result=ok
  else
    result="FINDING (see $log, reproducer in $findings/)"; status=1
  fi
  execs=$(grep -Eo 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -Eo '[0-9]+$' || echo "?")
  cov=$(grep -Eo 'cov: [0-9]+' "$log" | tail -1 | grep -Eo '[0-9]+' || echo "?")
  ft=$(grep -Eo 'ft: [0-9]+' "$log" | tail -1 | grep -Eo '[0-9]+' || echo "?")
  printf '%-13s %10s %8s %8s %s\n' "$t" "$execs" "$cov" "$ft" "$result"
done
exit $status
