#!/usr/bin/env bash
# Convergence study behind the integrator settings of the bundled failure campaign: the impact
# error of each body kind (the vehicle, its dropped elements, the fragments) against a tight
# reference (rel 1e-11, abs 1e-8, the stepper restarted at every model kink, for every body).
# 1. The ladder: the dropped elements and the fragments at each candidate tolerance, stepping
#    over the kinks (restart_at_kinks: false) or not, with the vehicle flown as in the reference
#    (so every body starts from the same state and only its own integrator differs).
# 2. The campaign as bundled (every body at its configured setting) against the same reference:
#    the error a user's footprint carries.
# 3. The vehicle looser than bundled, the other bodies as bundled.
# Per candidate, the impact errors (tools/bench/impact_errors.py) and the RHS evaluations and
# microseconds per RHS of each kind (the `cost per run` line of footprint run).
# Usage: tools/tolerance-study.sh [RUNS]   (default 300)
set -euo pipefail
repo="$(cd "$(dirname "$0")/.." && pwd)"
runs="${1:-300}"
bash "$repo/tools/build.sh" > /dev/null
fp="$repo/build/tools/cli/footprint"
camp="$repo/configs/campaign-delta2-failures.yaml"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
tight() {  # BODY: the set arguments of the reference integrator for campaign.BODY
  echo --set "campaign.$1.rel_tol=1e-11" --set "campaign.$1.abs_tol=1e-8" --set "campaign.$1.restart_at_kinks=true"
}
fly() {  # NAME LABEL SET...
  local name="$1" label="$2"
  shift 2
  "$fp" run "$camp" --runs "$runs" --out "$tmp/$name.h5" --quiet --threads 2 "$@" \
    --set campaign.record.histories.first=0 > "$tmp/$name.txt"
  grep '^cost per run' "$tmp/$name.txt" | sed "s/^/$label: /"
}
compare() { /usr/bin/python3 "$repo/tools/bench/impact_errors.py" "$tmp/reference.h5" "$tmp/$1.h5" "$1"; }
# shellcheck disable=SC2046
fly reference "reference (rel 1e-11, abs 1e-8, kinks restarted)" $(tight integrator) $(tight element_integrator) $(tight fragment_integrator)
for c in "1e-7 1e-4 false" "1e-6 1e-3 false" "1e-5 1e-2 true" "1e-5 1e-2 false" "1e-4 1e-1 false" "1e-3 1 false"; do
  set -- $c
  name="rel$1-kinks-$3"
  sets=()
  for body in element fragment; do
    sets+=(--set "campaign.${body}_integrator.rel_tol=$1" --set "campaign.${body}_integrator.abs_tol=$2"
           --set "campaign.${body}_integrator.restart_at_kinks=$3")
  done
  # shellcheck disable=SC2046
  fly "$name" "$name (rel $1, abs $2, restart_at_kinks $3)" $(tight integrator) "${sets[@]}"
  compare "$name"
done
fly bundled "bundled (every body as configured)"
compare bundled
# 3. The vehicle's own ladder: the vehicle looser than bundled, the other bodies as bundled (a
#    dropped element or a fragment starts from the vehicle's state, so it carries the vehicle's
#    error too).
for c in "3e-7 3e-4" "1e-6 1e-3" "1e-5 1e-2"; do
  set -- $c
  fly "vehicle-rel$1" "vehicle-rel$1 (vehicle rel $1, abs $2; the others as bundled)" \
    --set "campaign.integrator.rel_tol=$1" --set "campaign.integrator.abs_tol=$2"
  compare "vehicle-rel$1"
done
