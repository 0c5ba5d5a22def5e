#!/usr/bin/env bash
# What comes after the flying, at campaign sizes: the bundled failure sweep
# (configs/campaign-delta2-failures.yaml, histories off) flown once per size, then
# `footprint analyze` (configs/analysis-delta2.yaml), `footprint report` on that analysis and
# `footprint export` (KML, GeoJSON, CSV, the range's stations), each timed with its peak
# resident set size and what it writes. Usage: tools/bench-analysis.sh [RUNS ...] (default 500
# 10000; 100000 takes about 10 minutes of flying on 2 cores).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(500 10000)
bash "$repo/tools/build.sh" > /dev/null
fp="$repo/build/tools/cli/footprint"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
printf '\n| runs | impacts | step | wall s | peak RSS MB | writes MB |\n|---:|---:|---|---:|---:|---:|\n'
timed() {  # runs, impacts, step, output size command, command...
  local runs=$1 impacts=$2 step=$3 size=$4
  shift 4
  /usr/bin/time -f "%M %e" -o "$tmp/time.txt" "$@" > "$tmp/log.txt" 2>&1 || { cat "$tmp/log.txt" >&2; exit 1; }
  read -r rss wall < "$tmp/time.txt"
  awk -v n="$runs" -v i="$impacts" -v s="$step" -v w="$wall" -v m="$rss" -v f="$(eval "$size")" \
    'BEGIN { printf "| %d | %s | %s | %.1f | %.0f | %.1f |\n", n, i, s, w, m / 1024, f / 1e6 }'
}
for n in "${sizes[@]}"; do
  rm -rf "$tmp"/r.h5* "$tmp"/a.h5 "$tmp"/report "$tmp"/f.*
  timed "$n" "-" run "stat -c %s $tmp/r.h5" "$fp" run "$repo/configs/campaign-delta2-failures.yaml" --out "$tmp/r.h5" \
    --runs "$n" --quiet --set campaign.record.histories.first=0
  impacts=$(h5ls "$tmp/r.h5/impacts/run" | sed -E 's/.*\{([0-9]+).*/\1/')
  timed "$n" "$impacts" analyze "stat -c %s $tmp/a.h5" "$fp" analyze "$tmp/r.h5" \
    --config "$repo/configs/analysis-delta2.yaml" --out "$tmp/a.h5"
  timed "$n" "$impacts" report "du -sb $tmp/report | cut -f1" "$fp" report "$tmp/r.h5" --out "$tmp/report" \
    --analysis "$tmp/a.h5" --no-thesis
  timed "$n" "$impacts" export "cat $tmp/f.kml $tmp/f.geojson $tmp/f.csv | wc -c" "$fp" export "$tmp/a.h5" \
    --kml "$tmp/f.kml" --geojson "$tmp/f.geojson" --csv "$tmp/f.csv" --link-config "$repo/configs/link-delta2.yaml"
done
