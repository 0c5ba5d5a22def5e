#!/usr/bin/env bash
# Builds Footprint with AddressSanitizer + UndefinedBehaviorSanitizer (build-sanitize/, -O1 -g)
# and runs the whole test suite and the README's main job (the guided ascent, a 200-run failure
# campaign, its analysis, exports and report) under them. Any report fails the script. Takes
# about 40 minutes on 2 cores from a cold cache (see README, "Sanitizers and fuzzing"); run it
# before each release note. Usage: tools/check-sanitizers.sh [RUNS]   (default 200)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/install-deps.sh"
build="$root/build-sanitize"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
  -DFOOTPRINT_SANITIZE=ON > /dev/null
cmake --build "$build" -j "$(nproc)"
# halt_on_error: the first report ends the process, so a test that survives is clean.
export ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:abort_on_error=0:exitcode=99
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
export LSAN_OPTIONS="suppressions=$root/tools/sanitizer-suppressions.txt:print_suppressions=0"
start=$(date +%s)
(cd "$build" && ctest --output-on-failure -j "$(nproc)")
fp="$build/tools/cli/footprint"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
runs=${1:-200}
"$fp" simulate "$root/configs/delta2-guided.yaml" --out "$out/guided.h5" > /dev/null
"$fp" run "$root/configs/campaign-delta2-failures.yaml" --runs "$runs" --out "$out/c.h5" --quiet > /dev/null
"$fp" report "$out/c.h5" --out "$out/report" --analysis-config "$root/configs/analysis-delta2.yaml" > /dev/null
"$fp" export "$out/report/analysis.h5" --kml "$out/f.kml" --geojson "$out/f.geojson" --csv "$out/i.csv" > /dev/null
echo "sanitizers: the test suite and the main job ($runs runs) are clean ($(( $(date +%s) - start )) s after the build)"
