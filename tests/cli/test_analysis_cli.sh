#!/usr/bin/env bash
# End-to-end checks of `footprint analyze` and `footprint export`: a 100-run campaign of the
# bundled Delta II failures, analysed with and without configs/analysis-delta2.yaml, exported to
# KML, GeoJSON and CSV, and the KML and GeoJSON read back with GDAL's ogrinfo (Debian gdal-bin):
# layer names, feature counts, the launch site's coordinate. Usage: test_analysis_cli.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/../support/checks.sh"
command -v ogrinfo > /dev/null || { echo "FAILED: ogrinfo not found (tools/install-deps.sh installs gdal-bin)"; exit 1; }

check "help exits 0" "$fp analyze --help > /dev/null && $fp export --help > /dev/null"
check "a 100-run campaign" "$fp run $src/configs/campaign-delta2-failures.yaml --out $tmp/r.h5 --runs 100 --quiet > /dev/null"
check "analyze with the defaults" "$fp analyze $tmp/r.h5 --out $tmp/d.h5 > $tmp/d.txt && grep -q 'no population grid' $tmp/d.txt"
check "defaults: footprints, no casualty group" "h5ls $tmp/d.h5 > $tmp/ls.txt && grep -q groups $tmp/ls.txt && ! grep -q casualty $tmp/ls.txt"
check "analyze with the bundled config" "$fp analyze $tmp/r.h5 --config $src/configs/analysis-delta2.yaml --out $tmp/a.h5 > $tmp/a.txt"
check "Ec printed with its 95 % interval and verdict, population labelled" "grep -qE 'Ec \(all in the open\) = .* per flight \(95 %: \[.*\], SE .*\) vs the limit 1e-04: (within|exceeds|undecided)' $tmp/a.txt && grep -q 'approximate: GeoNames places' $tmp/a.txt && grep -q 'weights: stratified' $tmp/a.txt"
check "dominant sources and conditional Ec printed" "grep -qE 'dominant (phase: |sources: none)' $tmp/a.txt && grep -q 'conditional Ec per stratum vs 1e-03' $tmp/a.txt"
check "the IIP crosses the illustrative gate" "grep -q 'the nominal IIP crosses downrange_gate_70w' $tmp/a.txt"
check "two population layers, every impact covered, countries listed" "grep -q 'population layer florida' $tmp/a.txt && grep -q 'population layer world' $tmp/a.txt && grep -q 'every casualty-capable impact lies in a population layer' $tmp/a.txt && grep -q '^  countries: ' $tmp/a.txt"
check "analysis file: layers, coverage and countries" "h5ls -r $tmp/a.h5 > $tmp/ls2.txt && grep -q '/casualty/layers/share' $tmp/ls2.txt && grep -q '/casualty/coverage/uncovered_land' $tmp/ls2.txt && grep -q '/casualty/countries/ec_smoothed' $tmp/ls2.txt"
check "the raw Ec recomputed independently from the results and the layers (GDAL, h5py)" "/usr/bin/python3 $src/tests/cli/tools/recompute_ec.py $tmp/r.h5 $tmp/a.h5 $src/data/population/geonames-florida-30s.tif $src/data/population/world-dasymetric-0.1deg.tif"
# A layer over Florida alone: the impacts downrange fall outside it, on land for some (Africa),
# and the verdict cannot be within.
sed -e '/^    layers:/,/^    land_mask/{/name: world/,/country_table/d}' -e "s|\.\./data/|$src/data/|g" $src/configs/analysis-delta2.yaml > $tmp/florida.yaml
check "Florida alone: uncovered land reported, verdict undecided" "$fp analyze $tmp/r.h5 --config $tmp/florida.yaml --out $tmp/f.h5 > $tmp/f.txt && grep -qE 'outside every layer: [0-9.e+-]+ % on land' $tmp/f.txt && ! grep -q 'limit 1e-04: within' $tmp/f.txt && h5dump -d /casualty/coverage/uncovered_land $tmp/f.h5 | grep -qE '\(0\): [1-9]|\(0\): 0\.[0-9]*[1-9]'"
check "analysis file: layout and labels" "h5ls -r $tmp/a.h5 > $tmp/ls.txt && grep -q '/groups/ellipse_polygon' $tmp/ls.txt && grep -q '/casualty/top_casualties' $tmp/ls.txt && grep -q '/ship_hazard/contour_vertices' $tmp/ls.txt && grep -q '/grids/smoothed' $tmp/ls.txt && h5dump -a /casualty/population $tmp/a.h5 | grep -q real && grep -q '/strata/conditional_ec' $tmp/ls.txt && grep -q '/casualty/sources/share' $tmp/ls.txt && h5dump -a /groups/ellipse_semi_major/units $tmp/a.h5 | grep -q '\"m\"'"
check "analysis file names its campaign and source" "h5dump -a /campaign_name $tmp/a.h5 | grep -q delta2-failures && h5dump -a /source_file $tmp/a.h5 | grep -q r.h5 && h5dump -a /spec/analysis_yaml $tmp/a.h5 | grep synthetic > /dev/null"
sed -e 's/^  windows:/  windowz:/' -e "s|\.\./data/|$src/data/|g" $src/configs/analysis-delta2.yaml > $tmp/bad.yaml
line=$(grep -n '^  windowz:' $tmp/bad.yaml | cut -d: -f1)
check "bad analysis config: file:line and key" "! $fp analyze $tmp/r.h5 --config $tmp/bad.yaml --out $tmp/x.h5 2> $tmp/err.txt && grep -q \"bad.yaml:$line:3: analysis.windowz: unknown key\" $tmp/err.txt"
check "not a results file" "! $fp analyze $tmp/a.h5 --out $tmp/x.h5 2> $tmp/err.txt && grep -q 'not a campaign results file' $tmp/err.txt"
check "export without an output" "! $fp export $tmp/a.h5 2> /dev/null"
# Inputs are never destroyed: an output naming an input (also through an alias path) is refused
# before anything is written, and the input is unchanged.
sum_r=$(md5sum < $tmp/r.h5); sum_a=$(md5sum < $tmp/a.h5)
check "analyze --out the results file through an alias path is refused" "! $fp analyze $tmp/r.h5 --out $tmp/./r.h5 2> $tmp/err.txt && grep -q 'is the input' $tmp/err.txt && [ \"$(md5sum < $tmp/r.h5)\" = \"$sum_r\" ]"
check "export --csv onto the analysis file is refused" "! $fp export $tmp/a.h5 --csv $tmp/a.h5 2> $tmp/err.txt && grep -q 'is the input' $tmp/err.txt && [ \"$(md5sum < $tmp/a.h5)\" = \"$sum_a\" ]"
check "a failed analyze leaves no partial output" "! $fp analyze $tmp/a.h5 --out $tmp/y.h5 2> /dev/null && [ -z \"$(ls $tmp | grep 'y.h5')\" ]"
check "export of a results file is refused" "! $fp export $tmp/r.h5 --kml $tmp/x.kml 2> $tmp/err.txt && grep -q 'not a footprint analysis file' $tmp/err.txt"
check "export KML, GeoJSON, CSV" "$fp export $tmp/a.h5 --kml $tmp/a.kml --geojson $tmp/a.geojson --csv $tmp/a.csv > /dev/null"

impacts=$(h5ls $tmp/a.h5/impacts/latitude | sed -E 's/.*\{([0-9]+)\}.*/\1/')
site_lat=$(h5dump -a /nominal/site_latitude $tmp/a.h5 | sed -nE 's/.*\(0\): *([-0-9.e+]+).*/\1/p')
site_lon=$(h5dump -a /nominal/site_longitude $tmp/a.h5 | sed -nE 's/.*\(0\): *([-0-9.e+]+).*/\1/p')
ogrinfo -ro -al -so $tmp/a.kml > $tmp/kml.txt 2>&1
layers=$(grep '^Layer name:' $tmp/kml.txt | sed 's/Layer name: //' | tr '\n' ' ')
count() { awk -v l="$2" '/^Layer name:/ {n = $3} /^Feature Count:/ && n == l {print $3}' "$1"; }
check "KML layers" "[ \"$layers\" = 'impacts ellipses contours ship_hazard hazard_areas iip_trace ground_track destruct_lines iip_crossings launch_site risk_points ' ]"
check "KML impacts: one point per impact ($impacts)" "[ \"$(count $tmp/kml.txt impacts)\" = \"$impacts\" ]"
check "KML one launch site, 4 risk points, 3 destruct lines, 1 IIP trace" "[ $(count $tmp/kml.txt launch_site) = 1 ] && [ $(count $tmp/kml.txt risk_points) = 4 ] && [ $(count $tmp/kml.txt destruct_lines) = 3 ] && [ $(count $tmp/kml.txt iip_trace) = 1 ]"
near() { awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; exit !(d < 1e-6 && d > -1e-6) }'; }
point=$(ogrinfo -ro -al $tmp/a.kml launch_site 2>/dev/null | sed -nE 's/.*POINT Z? ?\(([-0-9.]+) ([-0-9.]+).*/\1 \2/p' | head -1)
check "KML launch site at the first nominal sample ($site_lat, $site_lon)" "near ${point% *} $site_lon && near ${point#* } $site_lat"
ogrinfo -ro -al -q $tmp/a.kml ellipses contours > $tmp/polygons.txt 2>&1
check "KML ellipses and contours read as (multi)polygons" "[ \$(grep -Ec '^  (MULTI)?POLYGON' $tmp/polygons.txt) = \$((\$(count $tmp/kml.txt ellipses) + \$(count $tmp/kml.txt contours))) ]"
check "KML is well-formed XML" "python3 -c 'import sys, xml.etree.ElementTree as E; E.parse(sys.argv[1])' $tmp/a.kml"
ogrinfo -ro -al -so $tmp/a.geojson > $tmp/geojson.txt 2>&1
total=$(awk '/^Feature Count:/ {s += $3} END {print s}' $tmp/kml.txt)
check "GeoJSON: one layer holding every KML feature ($total)" "grep -q '^Layer name: footprint' $tmp/geojson.txt && [ \"$(count $tmp/geojson.txt footprint)\" = \"$total\" ]"
point=$(ogrinfo -ro -al $tmp/a.geojson -where "layer='launch_site'" 2>/dev/null | sed -nE 's/.*POINT \(([-0-9.]+) ([-0-9.]+)\).*/\1 \2/p' | head -1)
check "GeoJSON launch site, lon lat order" "near ${point% *} $site_lon && near ${point#* } $site_lat"
ogrinfo -ro -al $tmp/a.geojson -where "layer='impacts'" > $tmp/impacts.txt 2>&1
check "GeoJSON impacts carry class, mode, failure time and weight" "[ \$(grep -c '^  POINT' $tmp/impacts.txt) = $impacts ] && grep -q '^  class (String) = ' $tmp/impacts.txt && grep -q '^  mode (String) = ' $tmp/impacts.txt && grep -q '^  failure_time_s (Real) = [0-9]' $tmp/impacts.txt && grep -qE '^  weight \(Real\) = [0-9]' $tmp/impacts.txt"
check "GeoJSON is valid JSON with longitudes in [-180, 180]" "python3 -c 'import json, sys
d = json.load(open(sys.argv[1]))
def walk(c):
    if isinstance(c[0], (int, float)): assert -180 <= c[0] <= 180 and -90 <= c[1] <= 90
    else: [walk(x) for x in c]
[walk(f[\"geometry\"][\"coordinates\"]) for f in d[\"features\"]]' $tmp/a.geojson"
check "CSV: a header and one row per impact" "[ \$(wc -l < $tmp/a.csv) = \$((impacts + 1)) ] && head -1 $tmp/a.csv | grep -q '^run,class,mode,window,failure_time_s,impact_time_s,weight,latitude_deg,longitude_deg,kinetic_energy_J'"
# One physical campaign sampled proportionally and with the failures oversampled 20x: the two
# stratified Ec estimates agree within their combined 95 % interval, and the oversampled one is
# the tighter (same run count).
strata=$src/tests/cli/data/campaign-strata.yaml
check "a stratified campaign, proportional" "$fp run $strata --out $tmp/p.h5 --quiet > /dev/null"
check "the same, failures oversampled 20x" "$fp run $strata --out $tmp/o.h5 --quiet --set campaign.sampling.failure_factor=20 > /dev/null"
check "the strata and weights are recorded" "h5ls -r $tmp/o.h5 > $tmp/ls.txt && grep -q '/strata/probability' $tmp/ls.txt && grep -q '/runs/weight' $tmp/ls.txt && h5dump -a /probability_model $tmp/o.h5 | grep -q stratified"
check "both analysed" "$fp analyze $tmp/p.h5 --config $src/tests/cli/data/analysis-uniform.yaml --out $tmp/pa.h5 > /dev/null && $fp analyze $tmp/o.h5 --config $src/tests/cli/data/analysis-uniform.yaml --out $tmp/oa.h5 > /dev/null"
check "proportional and oversampled Ec agree within their combined 95 % interval; oversampled tighter" "/usr/bin/python3 -c '
import h5py, math, sys
e = []
for f in sys.argv[1:]:
    with h5py.File(f) as h:
        c = h[\"casualty\"]
        e.append((float(c[\"estimate\"][()]), float(c[\"estimate_standard_error\"][()])))
(a, sa), (b, sb) = e
print(\"proportional %.3g +- %.2g, oversampled %.3g +- %.2g\" % (a, sa, b, sb))
assert a > 0 and b > 0
assert abs(a - b) <= 1.96 * math.hypot(sa, sb)
assert sb < sa' $tmp/pa.h5 $tmp/oa.h5"
# Neyman allocation from the oversampled pilot: explicit counts for the same runs, a smaller
# predicted standard error than the pilot's allocation, and a campaign that flies with them.
allocate_from_pilot() {
  $fp allocate $strata --pilot $tmp/oa.h5 --set campaign.sampling.failure_factor=20 --out $tmp/ney.yaml 2> $tmp/ney.txt || return 1
  grep -q 'allocation: counts' $tmp/ney.yaml || return 1
  [ "$(awk -F': ' '/^    "/ { n += $2 } END { print n }' $tmp/ney.yaml)" = 200 ] || return 1
  /usr/bin/python3 - $tmp/ney.txt <<'PY'
import re, sys
now, ney = map(float, re.search(r"runs: (\S+) with the campaign.s allocation, (\S+) with Neyman", open(sys.argv[1]).read()).groups())
print("predicted SE of Ec: pilot allocation %.3g, Neyman %.3g" % (now, ney))
assert 0 < ney <= now
PY
}
fly_allocated() {
  local set
  set=$(sed -n "s/^# --set '\(.*\)'$/\1/p" $tmp/ney.yaml)
  [ -n "$set" ] && $fp run $strata --out $tmp/n.h5 --quiet --set "$set" > /dev/null && h5dump -d /strata/runs $tmp/n.h5 > /dev/null
}
check "allocate: Neyman counts from a pilot" allocate_from_pilot
check "the campaign flies with the allocated counts" fly_allocated
check "allocate refuses a pilot of another probability model" "! $fp allocate $strata --pilot $tmp/oa.h5 --set campaign.probability.pf=0.2 2> $tmp/err.txt && grep -q 'another probability model' $tmp/err.txt"
half=$((impacts / 2))
check "above --max-impact-points the points are the documented selection" "$fp export $tmp/a.h5 --kml $tmp/h.kml --csv $tmp/h.csv --max-impact-points $half > $tmp/h.txt && grep -q \"impacts: $half of $impacts impacts\" $tmp/h.txt && ogrinfo -ro -al -so $tmp/h.kml > $tmp/hk.txt 2>&1 && [ \"\$(count $tmp/hk.txt impacts)\" = $half ] && [ \$((\$(wc -l < $tmp/h.csv) - 1)) = $half ] && grep -q ',sample$' $tmp/h.csv"
check "--all-impacts overrides it" "$fp export $tmp/a.h5 --csv $tmp/all.csv --max-impact-points $half --all-impacts > /dev/null && [ \$((\$(wc -l < $tmp/all.csv) - 1)) = $impacts ] && ! grep -q ',sample$' $tmp/all.csv"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
