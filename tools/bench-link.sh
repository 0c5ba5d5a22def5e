#!/usr/bin/env bash
# What the campaign's command link costs (configs/campaign-delta2-failures.yaml, its link section
# observed every 0.5 s and in the loop): the same runs flown with and without the section, one
# thread, alternately, REPEATS times each; the wall time per run of each, the vehicle's share
# (its flight carries the observer) and the difference in percent. The runs differ only where
# the link in the loop lost a destruct command (those fly on), so the RHS evaluations per run
# are shown too. Usage: tools/bench-link.sh [RUNS [REPEATS]] (default 1000 and 3).
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-1000}"
repeats="${2:-3}"
bash "$repo/tools/build.sh" > /dev/null
fp="$repo/build/tools/cli/footprint"
camp="$repo/configs/campaign-delta2-failures.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
# The campaign without its link section: the block from "  link:" to the next key of its level.
/usr/bin/python3 - "$camp" "$tmp/nolink.yaml" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
out, skip = [], False
for line in text.splitlines(keepends=True):
    if line.startswith("  link:"):
        skip = True
        continue
    if skip and re.match(r"^  [a-z#]", line) and not line.startswith("    "):
        skip = False
    if not skip:
        out.append(line)
open(sys.argv[2], "w").write("".join(out))
PY
grep -q '^  link:' "$tmp/nolink.yaml" && { echo "bench-link: the link section was not removed" >&2; exit 1; }
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
one() {  # label, campaign
  rm -f "$tmp"/r.h5*
  "$fp" run "$2" --out "$tmp/r.h5" --runs "$runs" --threads 1 --quiet --set campaign.record.histories.first=0 \
    --set "campaign.mission=$repo/configs/delta2-guided.yaml" > "$tmp/log.txt"
  local line rate rhs vehicle
  line=$(grep 'flown now' "$tmp/log.txt")
  rate=$(sed -E 's/.* s, ([0-9.]+) runs\/s.*/\1/' <<< "$line")
  rhs=$(sed -E 's/.*steps and ([0-9]+) RHS.*/\1/' <<< "$line")
  vehicle=$(grep '^cost per run' "$tmp/log.txt" | sed -E 's/.*vehicle ([0-9]+) RHS, [0-9]+ steps, ([0-9.]+) us\/RHS.*/\1 \2/')
  echo "$1 $rate $rhs $vehicle" >> "$tmp/rates.txt"
}
for ((k = 0; k < repeats; ++k)); do
  one without "$tmp/nolink.yaml"
  one with "$camp"
done
printf '\n| link section | runs/s (best of %d) | ms/run | RHS/run | vehicle RHS/run | vehicle us/RHS |\n|---|---:|---:|---:|---:|---:|\n' "$repeats"
awk '{ if (!($1 in best) || $2 > best[$1]) { best[$1] = $2; rhs[$1] = $3; vr[$1] = $4; vu[$1] = $5 } }
     END { for (k in best) printf "| %s | %.1f | %.2f | %d | %d | %.3f |\n", k, best[k], 1000 / best[k], rhs[k], vr[k], vu[k]
           printf "\nthe link section costs %.1f %% of a run (wall time per run, best of each)\n", 100 * (best["without"] / best["with"] - 1) }' \
  "$tmp/rates.txt"
