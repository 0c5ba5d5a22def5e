#!/usr/bin/env bash
# The report end to end: the plotting helpers' unit tests, a 64-run campaign, `footprint report`
# (which flies the thesis case and runs `footprint analyze` when it exists), then Debian's
# headless Chromium renders the page: the screenshot must not be blank and the page's own
# script must find every image decoded (data-images="ok" on <html>). A results-only report
# (--no-analysis --no-thesis) must render too. Usage: test_report.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3
source "$(dirname "$0")/../support/checks.sh"
t0=$(date +%s)

check "plotting helpers: unit tests" "$py $src/tests/report/test_plots.py $src"

check "64-run campaign" "$fp run $src/configs/campaign-delta2-failures.yaml --out $tmp/r.h5 --runs 64 --quiet > /dev/null"
# the bundled campaign's analysis settings (GeoNames population, windows, destruct lines) when
# footprint analyze and the config exist; the report runs the analysis itself
acfg=$src/configs/analysis-delta2.yaml
have_analyze=0; $fp analyze --help > /dev/null 2>&1 && have_analyze=1
extra=""; [ "$have_analyze" = 1 ] && [ -f "$acfg" ] && extra="--analysis-config $acfg"
check "footprint report" "$fp report $tmp/r.h5 --out $tmp/report $extra > $tmp/report.txt 2>&1 || { cat $tmp/report.txt; false; }"
page=$tmp/report/index.html
check "index.html written" "test -s $page"
# A config named on the command line is used or refused, never silently replaced by a default.
check "a named --analysis-config that does not exist is refused, nothing written" \
  "! $fp report $tmp/r.h5 --out $tmp/noa --analysis-config $tmp/none.yaml --no-thesis 2> $tmp/err.txt && grep -q 'analysis-config .*none.yaml: cannot open' $tmp/err.txt && [ ! -e $tmp/noa/index.html ]"
check "a named --thesis-config that does not exist is refused, nothing written" \
  "! $fp report $tmp/r.h5 --out $tmp/not --thesis-config $tmp/none.yaml --no-analysis 2> $tmp/err.txt && grep -q 'thesis-config .*none.yaml: cannot open' $tmp/err.txt && [ ! -e $tmp/not/index.html ]"
printf 'analysis: {colour: red}\n' > $tmp/bad-analysis.yaml
check "a named --analysis-config that analyze refuses stops the report" \
  "! $fp report $tmp/r.h5 --out $tmp/bad --analysis-config $tmp/bad-analysis.yaml --no-thesis > /dev/null 2> $tmp/err.txt && grep -q 'analyze failed with --analysis-config' $tmp/err.txt && [ ! -e $tmp/bad/index.html ]"
check "every image is an embedded PNG data URI" \
  "grep -o '<img [^>]*>' $page | grep -c 'src=\"data:image/png;base64,' > $tmp/n_img && \
   test \$(cat $tmp/n_img) -ge 6 && ! grep -o '<img [^>]*>' $page | grep -qv 'src=\"data:image/png;base64,'"
check "no external resources" "! grep -Eiq '(src|href)=\"(https?:)?//|<link |@import|url\\(' $page"
check "header: campaign, seed, runs, date, version" \
  "grep -q 'campaign: <b>delta2-failures' $page && grep -q 'seed: <b>20040615' $page && \
   grep -q 'runs: <b>64 done' $page && grep -q 'report generated: <b>20[0-9][0-9]-' $page && grep -q 'software: <b>footprint ' $page"
check "tables and specification" \
  "grep -q 'Runs by outcome' $page && grep -q 'per failure mode and' $page && grep -q 'Campaign YAML' $page && \
   grep -q 'name: delta2-failures' $page"
check "thesis mass-property figures 4-1, 4-5..4-9" \
  "for n in 4-1 4-5 4-6 4-7 4-8 4-9; do grep -q \"Thesis Fig. \$n\" $page || exit 1; done"
check "thesis file: elements add up to the vehicle (mass, parallel-axis inertia)" "$py - $tmp/report/thesis.h5 <<'EOF'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], 'r'); g = f['element_mass']
names = [n for n in g if n != 'time']
m = sum(g[n]['mass'][:] for n in names)
i = sum(np.nan_to_num(g[n]['inertia_about_vehicle_cm'][:]) for n in names)
sys.exit(0 if np.abs(m - f['vehicle/mass'][:]).max() < 1e-6 * f['vehicle/mass'][0]
         and np.abs(i - f['vehicle/inertia'][:]).max() < 1e-9 * np.abs(f['vehicle/inertia'][:]).max() else 1)
EOF"
if [ "$have_analyze" = 1 ]; then
  check "analysis run by report and shown" "test -s $tmp/report/analysis.h5 && grep -q 'Footprints: ellipses and containment contours' $page && grep -q 'Footprint of each body class' $page"
  if [ -n "$extra" ]; then
    check "casualty expectation shown with its interval, population labelled real (GeoNames, approximate)" \
      "grep -q 'Collective casualty expectation' $page && grep -q 'badge real' $page && grep -q '95 %: \\[' $page && \
       grep -q 'approximate: GeoNames places' $page && grep -q 'Probability model and strata' $page && \
       grep -q '450.101 collective limit' $page && grep -q 'Footprints by body class and failure-time window' $page"
  fi
fi

# --- headless Chromium
chrome=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$chrome" ]; then
  bad "chromium is not installed (tools/install-deps.sh installs Debian's chromium)"
else
  render() {  # render PAGE PNG: screenshot and DOM after load
    timeout 90 "$chrome" --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$tmp/chrome" \
      --screenshot="$2" --window-size=1280,4000 "file://$1" > /dev/null 2>&1 || true
    timeout 90 "$chrome" --headless --no-sandbox --disable-gpu --user-data-dir="$tmp/chrome" --dump-dom \
      --virtual-time-budget=5000 "file://$1" 2> /dev/null > "$2.dom" || true
  }
  not_blank() {  # not_blank PNG: a real page, not a white or single-colour image
    $py - "$1" <<'EOF'
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mi
im = mi.imread(sys.argv[1])[..., :3]
px = (np.round(im * 255).astype(np.uint32) @ np.array([65536, 256, 1], dtype=np.uint32)).ravel()
colours = np.unique(px).size
background = np.bincount(px).max() / px.size
dark = (im.mean(axis=2) < 0.35).mean()   # text, lines, the header band
print(f"  screenshot {im.shape[1]}x{im.shape[0]}: {colours} colours, {100 * background:.0f} % background, "
      f"{100 * dark:.1f} % dark")
sys.exit(0 if im.shape[0] >= 1000 and colours > 500 and background < 0.9 and dark > 0.01 else 1)
EOF
  }
  render "$page" "$tmp/page.png"
  check "chromium screenshot written" "test -s $tmp/page.png"
  check "screenshot is not blank" "not_blank $tmp/page.png"
  check "page script: every image rendered (data-images=ok)" \
    "grep -q 'data-images=\"ok\"' $tmp/page.png.dom && grep -q 'all [0-9]* figures rendered' $tmp/page.png.dom"
  # a broken image must be caught by the same check
  sed 's#src="data:image/png;base64,[A-Za-z0-9+/=]\{0,40\}#src="data:image/png;base64,AAAA#' "$page" > "$tmp/broken.html"
  render "$tmp/broken.html" "$tmp/broken.png"
  check "a page with a broken image is reported broken" "grep -q 'data-images=\"broken\"' $tmp/broken.png.dom"

  # results only: no analysis, no thesis
  check "results-only report" "$fp report $tmp/r.h5 --out $tmp/plain --no-analysis --no-thesis > /dev/null 2>&1"
  check "results-only page says so" "grep -q 'made from the campaign results file alone' $tmp/plain/index.html && \
    ! test -e $tmp/plain/analysis.h5"
  render "$tmp/plain/index.html" "$tmp/plain.png"
  check "results-only page renders with its images" \
    "grep -q 'data-images=\"ok\"' $tmp/plain.png.dom && not_blank $tmp/plain.png"
fi

check "bad input: missing results file" "! $fp report $tmp/none.h5 --out $tmp/x 2> $tmp/err.txt && grep -q 'cannot open' $tmp/err.txt"
echo "report test: $pass passed, $fail failed, $(( $(date +%s) - t0 )) s"
[ "$fail" -eq 0 ]
