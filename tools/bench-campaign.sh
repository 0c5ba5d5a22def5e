#!/usr/bin/env bash
# Campaign benchmark on the bundled failure sweep (configs/campaign-delta2-failures.yaml, all
# failure modes, dispersions, fragments; histories of selected runs off, the nominal with its
# IIP trace on): runs per second with 1 and 2 threads, steps and right-hand-side evaluations
# per run, peak memory (maximum resident set size) for a small and a large campaign, and the
# results file size per run; then, per kind of body (the vehicle, its dropped elements, the
# breakup fragments), RHS evaluations and steps per run and microseconds per RHS evaluation
# (the flight's wall time over its RHS count: the physical floor is their product).
# Usage: tools/bench-campaign.sh [SMALL_RUNS [LARGE_RUNS]]
# (default 1000 and 10000; the large one takes a few minutes on 2 cores).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
small="${1:-1000}"
large="${2:-10000}"
bash "$repo/tools/build.sh" > /dev/null
fp="$repo/build/tools/cli/footprint"
camp="$repo/configs/campaign-delta2-failures.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '\n| runs | threads | wall s | runs/s | steps/run | RHS/run | peak RSS MB | file MB | KB/run |\n'
printf '|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n'
one() {
  rm -f "$tmp"/r.h5*
  /usr/bin/time -f "%M %e" -o "$tmp/time.txt" "$fp" run "$camp" --out "$tmp/r.h5" --runs "$1" --threads "$2" \
    --quiet --set campaign.record.histories.first=0 > "$tmp/log.txt"
  read -r rss wall < "$tmp/time.txt"
  # "... (N flown now in T s, R runs/s, S steps and E RHS evaluations per run)"
  local rate steps rhs size line
  line=$(grep 'flown now' "$tmp/log.txt")
  rate=$(sed -E 's/.* s, ([0-9.]+) runs\/s.*/\1/' <<< "$line")
  steps=$(sed -E 's/.*runs\/s, ([0-9]+) steps.*/\1/' <<< "$line")
  rhs=$(sed -E 's/.*steps and ([0-9]+) RHS.*/\1/' <<< "$line")
  size=$(stat -c %s "$tmp/r.h5")
  grep '^cost per run' "$tmp/log.txt" | sed "s/^/$1 runs, $2 threads: /" >> "$tmp/costs.txt"
  awk -v n="$1" -v t="$2" -v w="$wall" -v r="$rate" -v s="$steps" -v e="$rhs" -v m="$rss" -v f="$size" \
    'BEGIN { printf "| %d | %d | %.1f | %s | %s | %s | %.0f | %.1f | %.2f |\n", n, t, w, r, s, e, m / 1024, f / 1e6, f / 1024 / n }'
}
one "$small" 1
one "$small" 2
one "$large" 2
printf '\n| runs | threads | body | RHS/run | steps/run | us/RHS | ms/run |\n|---:|---:|---|---:|---:|---:|---:|\n'
while IFS= read -r line; do
  head=${line%%: cost per run: *}; n=${head%% runs*}; t=${head#*, }; t=${t%% threads}
  IFS=';' read -ra parts <<< "${line#*: cost per run: }"
  for p in "${parts[@]}"; do
    read -r body rhs _ steps _ us _ <<< "$p"
    awk -v n="$n" -v t="$t" -v b="$body" -v r="$rhs" -v s="$steps" -v u="$us" \
      'BEGIN { printf "| %d | %d | %s | %d | %d | %.2f | %.1f |\n", n, t, b, r, s, u, r * u / 1000 }'
  done
done < "$tmp/costs.txt"
echo
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
