#!/usr/bin/env bash
# A campaign's link section end to end (the bundled Delta II failure campaign, 64 runs): the
# command link observed along every run agrees with footprint link recomputing it afterwards from
# the recorded histories on the same 0.5 s grid (least margin, first time below each threshold,
# seconds below); with a dead link in the loop no destruct takes effect (every rule's command
# lost, no run terminated); analyze reports the shares per stratum and mode and the lost runs'
# Ec; replay reproduces a run flown with the link in the loop; bad link sections are refused
# with file, line and key. Usage: test_campaign_link_cli.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/../support/checks.sh"
camp=$src/configs/campaign-delta2-failures.yaml
record="--set campaign.record.sample_interval=0.5 --set 'campaign.record.histories={first: 4, per_stratum: 1}'"

check "the campaign flies with its link section" "$fp run $camp --out $tmp/c.h5 --runs 64 --threads 2 --quiet $record > /dev/null"
check "the link columns and the recorded link config" "h5ls -r $tmp/c.h5 > $tmp/ls.txt && for d in link_min_margin link_first_below_nominal link_seconds_below_worst link_margin_at_command fts_command fts_command_time; do grep -q \"/runs/\$d \" $tmp/ls.txt || exit 1; done && h5dump -a /spec/link_yaml $tmp/c.h5 | grep -q fts_cape"
check "footprint link on the recorded histories" "$fp link $tmp/c.h5 --config $src/configs/link-delta2.yaml --out $tmp/l.h5 > /dev/null"
agree() {
  /usr/bin/python3 - "$tmp/c.h5" "$tmp/l.h5" <<'PY'
import sys, h5py, numpy as np
c, l = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
runs = c["/runs"]
row = {int(r): i for i, r in enumerate(runs["run"][()].ravel())}
compared = 0
for name in l["/link"]:
    if not name.startswith("run_"):
        continue
    i = row[int(name[4:])]
    t = l["/link"][name]["time"][()].ravel()
    m = l["/link"][name]["best_command_margin_db"][()].ravel()
    on = np.abs(t * 2 - np.round(t * 2)) < 1e-9  # the observer's grid (the history's last sample is off it)
    t, m = t[on], m[on]
    got = runs["link_min_margin"][i]
    assert (np.isneginf(got) and np.isneginf(m.min())) or abs(got - m.min()) < 1e-6, (name, got, m.min())
    below = m < 12
    first = runs["link_first_below_nominal"][i]
    assert (np.isnan(first) and not below.any()) or first == t[below][0], (name, first)
    assert runs["link_seconds_below_nominal"][i] == 0.5 * below.sum(), (name, runs["link_seconds_below_nominal"][i], below.sum())
    assert runs["link_seconds_below_worst"][i] == 0.5 * (m < 6).sum(), name
    seen = np.isfinite(m)
    assert runs["link_seconds_out_of_view"][i] == 0.5 * (~seen).sum(), name
    v = runs["link_min_margin_in_view"][i]
    assert (np.isnan(v) and not seen.any()) or abs(v - m[seen].min()) < 1e-6, (name, v)
    compared += 1
assert compared >= 20, compared
print("observer and footprint link agree on %d recorded runs" % compared)
PY
}
check "the observer's margins are footprint link's on the same grid" agree

# A dead link (10^-13 of the power) in the loop: no command gets through.
sed -e 's/eirp_dbw: 50/eirp_dbw: -80/g' -e "s#\.\./data/#$src/data/#g" $src/configs/link-delta2.yaml > $tmp/dead.yaml
check "a dead command link in the loop terminates nothing" "$fp run $camp --out $tmp/d.h5 --runs 64 --threads 2 --quiet --set campaign.link.config=$tmp/dead.yaml > /dev/null && /usr/bin/python3 -c '
import h5py, numpy as np
r = h5py.File(\"$tmp/d.h5\")[\"/runs\"]
end = [e.decode() for e in r[\"end\"][()].ravel()]
cmd = [e.decode() for e in r[\"fts_command\"][()].ravel()]
rule = [e.decode() for e in r[\"fts_rule\"][()].ravel()]
assert \"terminated\" not in end, end
due = np.isfinite(r[\"link_margin_at_command\"][()].ravel())  # a rule fired and the flight lasted its delay
assert due.sum() >= 5 and all(cmd[k] == \"lost\" for k in np.flatnonzero(due)), (due, cmd)
assert all(cmd[k] == \"none\" and (not rule[k] or not due[k]) for k in np.flatnonzero(~due))
'"
check "analyze: the command link per stratum and mode, the lost runs' Ec" "$fp analyze $tmp/d.h5 --config $src/configs/analysis-delta2.yaml --out $tmp/a.h5 > /dev/null && /usr/bin/python3 -c '
import h5py, numpy as np
g = h5py.File(\"$tmp/a.h5\")[\"/command_link\"]
assert g.attrs[\"in_the_loop\"] == 1
s = g[\"strata\"]
assert len(s[\"label\"]) >= 20
for k in (\"closed_share\", \"worst_case_share\", \"nominal_share\"):
    v = s[k][()].ravel()
    assert ((v >= 0) & (v <= 1)).all(), k
assert (s[\"nominal_share\"][()] <= s[\"worst_case_share\"][()]).all() and (s[\"worst_case_share\"][()] <= s[\"closed_share\"][()]).all()
assert g.attrs[\"lost\"] >= 5 and g.attrs[\"lost_probability\"] > 0
assert abs(g[\"modes\"][\"lost_probability\"][()].sum() - g.attrs[\"lost_probability\"]) < 1e-15
'"
lost_run=$(/usr/bin/python3 -c "
import h5py
r = h5py.File('$tmp/d.h5')['/runs']
print(next(int(r['run'][i]) for i in range(len(r['run'])) if r['fts_command'][i] == b'lost'))")
check "replay reproduces a run whose command was lost" "$fp replay $tmp/d.h5 $lost_run --out $tmp/r.h5 > $tmp/r.txt"

bad() {  # name, the --set, the text expected in the message
  check "$1" "! $fp validate $camp --set '$2' 2> $tmp/err.txt && grep -q -- \"$3\" $tmp/err.txt"
}
bad "an unknown key in the link section" "campaign.link.colour=red" "campaign.link.colour"
bad "retries without the link in the loop" "campaign.link={config: link-delta2.yaml, retry_window: 5}" "campaign.link.retry_window: belongs to the link in the loop"
bad "a missing link config" "campaign.link.config=nowhere.yaml" "nowhere.yaml"
bad "a sample interval of 0" "campaign.link.sample_interval=0" "campaign.link.sample_interval: expected"
printf 'link:\n  stations:\n    - {name: cape, latitude_deg: 28.48, longitude_deg: -80.57}\n  links:\n    - {name: tm, from: vehicle, to: cape, frequency_mhz: 2250, eirp_dbw: 10, threshold_dbm: -115}\n' > $tmp/tm.yaml
bad "a link config without a command uplink" "campaign.link.config=$tmp/tm.yaml" "campaign.link.config: .*no command link to the vehicle"

echo "$pass passed, $fail failed"
test "$fail" -eq 0
