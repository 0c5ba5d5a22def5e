#!/usr/bin/env bash
# footprint reconstruct end to end: the SES-9 webcast telemetry with configs/falcon9-ses9.yaml
# gives RECON.h5 with the documented datasets and a curves file whose thrust_curve a launch
# config accepts; the plot script draws it; bad inputs give a message and a non-zero exit and
# leave no output. Usage: test_reconstruct_cli.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
source "$(dirname "$0")/../support/checks.sh"
ses9=$src/data/telemetry/falcon9-ses9/raw.json
f9=$src/configs/falcon9-ses9.yaml

check "reconstruct SES-9" "$fp reconstruct $ses9 --vehicle $f9 --out $tmp/r.h5 --curves $tmp/c.yaml --liftoff-mass-sd 12000 > $tmp/out.txt"
check "summary names the burns and the kinks" "grep -q 'first_stage .*cutoff from data' $tmp/out.txt && grep -q 'kinks of the speed' $tmp/out.txt"
contents() {
  /usr/bin/python3 - $tmp/r.h5 <<'PY'
import sys, h5py, numpy as np
f = h5py.File(sys.argv[1], "r")
t = f["thrust/time"][()]
n = len(t)
for name in ["thrust/magnitude", "thrust/sd", "thrust/lower", "thrust/upper", "thrust/vacuum", "mass", "mass_sd",
             "mass_flow", "kinematics/speed", "kinematics/altitude", "kinematics/flight_path_angle"]:
    assert f[name].shape == (n,), name
assert f["thrust/magnitude"].attrs["units"] in (b"N", "N")
assert np.all(np.diff(t) > 0), "times strictly increasing"
assert np.all(f["thrust/lower"][()] <= f["thrust/upper"][()])
m = f["mass"][()]
assert abs(m[0] - f.attrs["liftoff_mass_kg"]) < 1e-6 and np.all(np.diff(m) <= 1e-9), "the mass only falls"
motors = [x.decode() if isinstance(x, bytes) else x for x in f["burns/motor"][()]]
assert set(motors) == {"first_stage", "second_stage"}
assert "first_stage" in f["thrust_curve"] and f["thrust_curve/first_stage"].shape[1] == 2
assert len(f["assumptions"][()]) >= 5
print("RECON.h5: %d points, %d kinks" % (n, len(f["events/kink_time"][()])))
PY
}
check "RECON.h5 holds thrust, band, mass, kinematics, burns, curves, assumptions" contents
# The curves file is ready to paste: the first stage's curve in place of its thrust and burn_time.
paste_curve() {
  /usr/bin/python3 - $f9 $tmp/c.yaml $tmp/f9r.yaml <<'PY' || return 1
import re, sys
import yaml
config, curves, out = sys.argv[1:4]
text = open(config).read()
points = yaml.safe_load(open(curves))["first_stage"]["thrust_curve"]
assert len(points) > 100 and points[0][0] == 0.0, "a curve from ignition, every second"
curve = "thrust_curve: [" + ", ".join(f"[{t!r}, {f!r}]" for t, f in points) + "]"
new, n = re.subn(r"thrust: 7425000, burn_time: 162,", curve + ",", text)
assert n == 1
open(out, "w").write(new)
PY
  $fp validate $tmp/f9r.yaml | grep -q 'ok (launch'
}
check "the reconstructed thrust_curve is accepted by a launch config" paste_curve
check "plots" "/usr/bin/python3 $src/tools/plots/reconstruction.py $tmp/r.h5 --out $tmp/plots --nominal 6806000 > $tmp/p.txt && test -s $tmp/plots/thrust.png && test -s $tmp/plots/mass.png && test -s $tmp/plots/kinematics.png"

# State tracks: a simulated launch (HDF5, with attitude: the 3-D inversion) and a tracking table.
d2=$src/configs/delta2-ascent.yaml
check "reconstruct a simulated flight from its HDF5 file" "$fp simulate $d2 --out $tmp/d2.h5 > /dev/null && $fp reconstruct $tmp/d2.h5 --vehicle $d2 --out $tmp/d2r.h5 > $tmp/d2.txt && grep -q '3-D with attitude' $tmp/d2.txt && h5ls $tmp/d2r.h5/thrust | grep -q angle_from_body_axis"
check "the same without its attitude" "$fp reconstruct $tmp/d2.h5 --vehicle $d2 --out $tmp/d2r0.h5 --no-attitude | grep -q 'zero angle of attack'"
check "reconstruct a tracking table" "$fp reconstruct $src/tests/fuzz/corpus/tracking/delta2-ecef-0-120s.csv --vehicle $d2 --out $tmp/csv.h5 | grep -q 'first_stage'"
$fp simulate $src/configs/ballistic-sounding.yaml --out $tmp/ball.h5 > /dev/null

refused() {  # $1: what; $2: expected message (grep -E); the rest: arguments
  local what=$1 msg=$2; shift 2
  if $fp reconstruct "$@" > /dev/null 2> $tmp/err.txt; then bad "$what: accepted"; return; fi
  if grep -Eq -- "$msg" $tmp/err.txt; then ok "$what"; else bad "$what: message was: $(cat $tmp/err.txt)"; fi
}
refused "no vehicle" "expected --vehicle" $ses9 --out $tmp/x.h5
refused "no output" "expected --out" $ses9 --vehicle $f9
refused "a ballistic config as the vehicle" "not a launch config" $ses9 --vehicle $src/configs/ballistic-sounding.yaml --out $tmp/x.h5
refused "unknown format" "not a known track format" $ses9 --vehicle $f9 --out $tmp/x.h5 --format radar
cp $ses9 $tmp/track.dat
refused "format not told by the name" "cannot tell the track's format" $tmp/track.dat --vehicle $f9 --out $tmp/x.h5
refused "missing track" "cannot (be )?(open|read)" $tmp/none.json --vehicle $f9 --out $tmp/x.h5
refused "output over the track" "(same file|input)" $ses9 --vehicle $f9 --out $ses9
refused "bad step" "--step must be" $ses9 --vehicle $f9 --out $tmp/x.h5 --step 0
refused "a curve step finer than the track resolves" "--curve-step .* is finer than the track resolves: at least 0.001" $ses9 --vehicle $f9 --out $tmp/x.h5 --curve-step 1e-300
refused "a smoothing step finer than the track resolves" "--step .* is finer than the track resolves" $ses9 --vehicle $f9 --out $tmp/x.h5 --step 1e-9
refused "a ballistic body's file as a track" "no /vehicle group" $tmp/ball.h5 --vehicle $d2 --out $tmp/x.h5
refused "a YAML file as an HDF5 track" "cannot be read as HDF5" $d2 --format h5 --vehicle $d2 --out $tmp/x.h5
printf '# frame: ecef\ntime,x,y,z\n0,6378,0,0\n1,6379,0,0\n' > $tmp/km.csv
refused "a tracking table in km" "positions are in m" $tmp/km.csv --vehicle $d2 --out $tmp/x.h5
echo '{"time": [0, 1, 2], "velocity": [0, 10, 20], "altitude": [0, 0.005, 0.02]}' > $tmp/short.json
refused "too few samples" "too few samples" $tmp/short.json --vehicle $f9 --out $tmp/x.h5
echo '{"time": [0, 1, 1, 2], "velocity": [0, 10, 20, 30], "altitude": [0, 0.005, 0.02, 0.04]}' > $tmp/dup.json
refused "duplicate time" "duplicate" $tmp/dup.json --vehicle $f9 --out $tmp/x.h5
/usr/bin/python3 -c "
import json; d = json.load(open('$ses9')); d['altitude'] = [a * 1000 for a in d['altitude']]; json.dump(d, open('$tmp/metres.json', 'w'))"
refused "altitude in metres" "altitude" $tmp/metres.json --vehicle $f9 --out $tmp/x.h5
check "no output left by the refusals" "test ! -e $tmp/x.h5 && ! ls $tmp | grep -q '\.tmp'"

echo "$pass passed, $fail failed"
test $fail -eq 0
