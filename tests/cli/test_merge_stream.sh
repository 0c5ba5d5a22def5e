#!/usr/bin/env bash
# The streaming merge on more shards than it opens at once (300 > 64: merged 64 at a time into
# temporary files, then those): 300 shards of a 3 000-run campaign made from a real 64-run file
# (tools/fake_shards.py gives run i the rows of template run i % 64), merged, give every run
# once in run order with its impacts in order, the values a correct merge must give (computed
# by the script independently), no temporary file left; a missing shard is refused with nothing
# under the final name, and so is a shard with a malformed column. Usage: test_merge_stream.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/../support/checks.sh"
py=/usr/bin/python3; tools=$src/tests/cli/tools

check "a real 64-run campaign as the template" \
  "$fp run $src/configs/campaign-delta2-failures.yaml --runs 64 --out $tmp/t.h5 --quiet --set campaign.record.histories.first=0 > /dev/null"
check "300 shards of 3 000 runs made from it" "$py $tools/fake_shards.py $tmp/t.h5 $tmp/s 3000 300 --expect $tmp/expect.npz"
check "merged" "$fp merge $tmp/m.h5 $tmp/s/shard-*-of-300.h5 > $tmp/out.txt 2> $tmp/err.txt && grep -q '3000 runs' $tmp/out.txt"
check "every run once in run order, the impacts in order, the values as expected" "$py -c \"
import h5py, numpy as np, sys
e = np.load('$tmp/expect.npz'); f = h5py.File('$tmp/m.h5', 'r'); t = h5py.File('$tmp/t.h5', 'r')
ok = np.array_equal(f['runs/run'][()], e['run']) and np.array_equal(f['impacts/run'][()], e['impact_run'])
ok = ok and np.array_equal(f['impacts/time'][()], e['impact_time'])
ok = ok and np.array_equal(f['runs/failure_time'][()], t['runs/failure_time'][()][np.arange(3000) % 64])
ok = ok and list(f['runs/end'].asstr()[()]) == [t['runs/end'].asstr()[i % 64] for i in range(3000)]
ok = ok and np.array_equal(f['runs/rate_impulse'][()], t['runs/rate_impulse'][()][np.arange(3000) % 64])
ok = ok and f.attrs['runs_done'] == 3000 and f.attrs['shard_count'] == 1 and 'nominal' in f
sys.exit(0 if ok else 1)\""
check "no temporary file left" "[ -z \"\$(ls $tmp | grep merge-)\" ]"
mv $tmp/s/shard-117-of-300.h5 $tmp/shard-117.h5
check "a shard missing is refused, nothing under the final name" \
  "! $fp merge $tmp/m2.h5 $tmp/s/shard-*-of-300.h5 2> $tmp/err.txt && grep -q 'shard 117 missing' $tmp/err.txt && [ -z \"\$(ls $tmp | grep 'm2.h5\\|merge-')\" ]"
mv $tmp/shard-117.h5 $tmp/s/shard-117-of-300.h5
# A shard whose columns have the wrong shape (position_g with 2 values a row, a 2-D latitude):
# refused with the column named, before anything is written.
for case in "position_g|2" "latitude|1x2"; do
  IFS='|' read -r col shape <<< "$case"
  cp $tmp/s/shard-003-of-300.h5 $tmp/bad.h5
  $py -c "
import h5py, numpy as np
f = h5py.File('$tmp/bad.h5', 'r+'); g = f['impacts']; v = g['$col'][()]
del g['$col']
g['$col'] = v[:, :2] if '$shape' == '2' else np.stack([v, v], axis=1)"
  check "a shard with a malformed /impacts/$col is refused before any output" \
    "! $fp merge $tmp/m3.h5 \$(ls $tmp/s/shard-*-of-300.h5 | sed 's|$tmp/s/shard-003-of-300.h5|$tmp/bad.h5|') 2> $tmp/err.txt && grep -q 'impacts/$col has 2 values a row, expected' $tmp/err.txt && [ -z \"\$(ls $tmp | grep 'm3.h5\\|merge-')\" ]"
done
echo "$pass passed, $fail failed"
[ $fail = 0 ]
