#!/usr/bin/env bash
# The main job on the bundled default: builds, flies the guided Delta II ascent
# (configs/delta2-guided.yaml: event timeline, orbit, dropped stages to impact; HDF5 history),
# then the failure campaign (configs/campaign-delta2-failures.yaml, the same guided mission at
# analyst-level dispersions) flown until decided: a first round of RUNS runs, then rounds of RUNS
# runs allocated to the strata whose verdicts are still open, until the collective Ec and every
# conditional Ec are decided against the limits of configs/analysis-delta2.yaml (GeoNames places
# near the pad, a dasymetric world population downrange) or 10 x RUNS runs are spent; then its
# footprint analysis, the link margins of configs/link-delta2.yaml along the ascent and the
# recorded runs, the KML / GeoJSON / CSV exports and the HTML report, all into results/.
# Usage: tools/run.sh [RUNS]   (default 500 runs a round; about three minutes on 2 cores)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/tools/build.sh"
out="$root/results"
mkdir -p "$out"
fp="$root/build/tools/cli/footprint"
rm -f "$out/delta2-ascent.h5"  # the open-loop ascent of earlier versions
"$fp" simulate "$root/configs/delta2-guided.yaml" --out "$out/delta2-guided.h5"
echo
runs=${1:-500}
rm -f "$out/campaign-delta2-failures.h5" "$out/campaign-delta2-failures.h5.journal"
"$fp" run "$root/configs/campaign-delta2-failures.yaml" --runs "$runs" --out "$out/campaign-delta2-failures.h5" \
  --until-decided --analysis-config "$root/configs/analysis-delta2.yaml" --budget $((10 * runs)) \
  --set 'campaign.record.histories={first: 4, per_stratum: 1}'   # every failure mode's flight in the report
echo
# The range's links (configs/link-delta2.yaml) along the nominal ascent and the campaign's recorded runs.
"$fp" link "$out/delta2-guided.h5" --config "$root/configs/link-delta2.yaml" --out "$out/link-delta2-guided.h5"
"$fp" link "$out/campaign-delta2-failures.h5" --config "$root/configs/link-delta2.yaml" --out "$out/link-campaign.h5" \
  | sed '/^run_[0-9]* [a-z0-9_]* ([^)]*, [a-z]*): /d'   # per flight the command summary (each link's figures are in the file)
echo
"$fp" analyze "$out/campaign-delta2-failures.h5" --config "$root/configs/analysis-delta2.yaml" --out "$out/analysis.h5" \
  > /dev/null
# The worst command link of each failure mode (the analysis names the run), re-flown and its
# links computed: the report draws their margin against time with the nominal's.
rm -rf "$out/worst-link"
mkdir -p "$out/worst-link"
worst=()
while read -r mode run; do
  "$fp" replay "$out/campaign-delta2-failures.h5" "$run" --out "$out/worst-link/$mode-run$run.h5" > /dev/null
  "$fp" link "$out/worst-link/$mode-run$run.h5" --config "$root/configs/link-delta2.yaml" \
    --out "$out/worst-link/link-$mode-run$run.h5" > /dev/null
  worst+=(--link "$out/worst-link/link-$mode-run$run.h5")
done < <(/usr/bin/python3 -c '
import sys, h5py
m = h5py.File(sys.argv[1])["/command_link/modes"]
text = lambda v: v.decode() if isinstance(v, bytes) else str(v)
for label, run in zip(m["label"][()].ravel(), m["worst_run"][()].ravel()):
    if text(label) != "nominal":
        print(text(label), int(run))' "$out/analysis.h5")
echo "re-flown: the worst command link of $(( ${#worst[@]} / 2 )) failure modes (results/worst-link)"
rm -rf "$out/report"
"$fp" report "$out/campaign-delta2-failures.h5" --out "$out/report" --analysis "$out/analysis.h5" \
  --link "$out/link-delta2-guided.h5" "${worst[@]}" --link "$out/link-campaign.h5"
"$fp" export "$out/analysis.h5" --kml "$out/footprint.kml" --geojson "$out/footprint.geojson" \
  --csv "$out/impacts.csv" --link-config "$root/configs/link-delta2.yaml"   # with the range's stations and coverage
echo
echo "results in $out:"
echo "  report/index.html                 the footprint report (open it in a browser)"
echo "  campaign-delta2-failures.h5       runs, impacts, nominal with IIP trace, histories (h5ls -r)"
echo "  analysis.h5                       footprint statistics, probability grids, Ec, IIP, the command link"
echo "  footprint.kml / .geojson / impacts.csv   for Google Earth, QGIS, a spreadsheet"
echo "  delta2-guided.h5                  the nominal ascent's full history"
echo "  link-*.h5                         link margins along the ascent and the recorded runs"
echo "  worst-link/                       the worst command link of each failure mode, re-flown, with its margins"
