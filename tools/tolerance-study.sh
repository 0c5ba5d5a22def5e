#!/usr/bin/env bash
# Convergence study behind the integrator tolerances of the dropped elements and the fragments
# (campaign keys element_integrator, fragment_integrator): the bundled failure campaign flown
# with those bodies at a tight reference (rel 1e-11, abs 1e-8) and at each candidate, the
# vehicle alike in all (so every body starts from the same state); per candidate, the impact
# error of each body kind against the reference (tools/bench/impact_errors.py) and the RHS
# evaluations and microseconds per RHS of each kind (the `cost per run` line of footprint run).
# Usage: tools/tolerance-study.sh [RUNS]   (default 300)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-300}"
bash "$repo/tools/build.sh" > /dev/null
fp="$repo/build/tools/cli/footprint"
camp="$repo/configs/campaign-delta2-failures.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fly() {  # NAME REL ABS
  local sets=()
  for body in element fragment; do
    sets+=(--set "campaign.${body}_integrator.rel_tol=$2" --set "campaign.${body}_integrator.abs_tol=$3")
  done
  "$fp" run "$camp" --runs "$runs" --out "$tmp/$1.h5" --quiet --threads 2 "${sets[@]}" \
    --set campaign.record.histories.first=0 > "$tmp/$1.txt"
  grep '^cost per run' "$tmp/$1.txt" | sed "s/^/$1 (rel $2, abs $3): /"
}
fly reference 1e-11 1e-8
for c in "1e-7 1e-4" "1e-6 1e-3" "1e-5 1e-2" "1e-4 1e-1" "1e-3 1"; do
  set -- $c
  name="rel$1"
  fly "$name" "$1" "$2"
  /usr/bin/python3 "$repo/tools/bench/impact_errors.py" "$tmp/reference.h5" "$tmp/$name.h5" "$name"
done
