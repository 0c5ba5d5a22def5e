#!/usr/bin/env bash
# Faults a campaign must survive, end to end: a journal damaged by a disk fault, a bad
# copy or a second writer (a changed digit, random bit flips, a run outside the campaign, two
# different records of a run) is found on --resume, the damaged runs are flown again and the
# results equal an undisturbed campaign's; merge and replay refuse a results file and a journal
# that disagree; SIGTERM and SIGINT finish the batch in flight, exit 128+signal and resume to the
# same results; a full disk (a file-size limit, and a real full tmpfs when this runs as root) is a
# clear error naming the file, leaves nothing under the final name, and --resume after space is
# freed finishes identically. Usage: test_faults_cli.sh FOOTPRINT SOURCE_DIR
set -euo pipefail
fp=$1; src=$2; tmp=$(mktemp -d); mnt=""
cleanup() { [ -n "$mnt" ] && umount "$mnt" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
source "$(dirname "$0")/../support/checks.sh"
py=/usr/bin/python3; tools=$src/tests/cli/tools
camp=$src/configs/campaign-delta2-failures.yaml
run() { $fp run $camp --runs 64 --quiet "$@"; }
same() { $py $tools/h5same.py "$1" "$2"; }

check "the reference campaign" "run --out $tmp/ref.h5 > /dev/null"

# A damaged journal, resumed: every damaged record is dropped, its run flown again.
cp $tmp/ref.h5.journal $tmp/j.h5.journal
$py $tools/journal_edit.py $tmp/j.h5.journal digit 5
$py $tools/journal_edit.py $tmp/j.h5.journal flips 3 7
$py $tools/journal_edit.py $tmp/j.h5.journal foreign 93
$py $tools/journal_edit.py $tmp/j.h5.journal second 9
check "a damaged journal is resumed, naming what it dropped" "run --out $tmp/j.h5 --resume > /dev/null 2> $tmp/err.txt && grep -q 'records dropped: 4 fail their check (damaged or malformed), 1 of a run outside the campaign or its shard, 2 of 1 run with differing records (run 9; none kept)' $tmp/err.txt && grep -q 'j.h5.journal.rejected' $tmp/err.txt"
check "the damaged runs were flown again: the results equal the undisturbed campaign's" "same $tmp/ref.h5 $tmp/j.h5"
check "the journal was compacted: a second resume drops nothing" "run --out $tmp/j.h5 --resume > /dev/null 2> $tmp/err.txt && [ ! -s $tmp/err.txt ]"
check "the dropped lines are kept aside" "[ \$(wc -l < $tmp/j.h5.journal.rejected) = 7 ]"
check "a journal of the format without checks is refused with a clear message" "sed '1s/^FPJ4/H/' $tmp/ref.h5.journal > $tmp/old.h5.journal && ! run --out $tmp/old.h5 --resume 2> $tmp/err.txt && grep -q 'older footprint, without a check per record' $tmp/err.txt"

# Results and journal compared by merge and replay (the per-run CRC in /runs/journal_check).
check "replay confirms the run against its journal" "$fp replay $tmp/ref.h5 7 --out $tmp/r7.h5 | grep -q 'the results file and its journal agree on this run'"
check "two shards" "run --out $tmp/s0.h5 --shard 0/2 > /dev/null && run --out $tmp/s1.h5 --shard 1/2 > /dev/null"
check "merge refuses a split with a shard missing" "! $fp merge $tmp/m1.h5 $tmp/s0.h5 2> $tmp/err.txt && grep -q 'split in 2 shards; shard 1 missing' $tmp/err.txt && [ ! -e $tmp/m1.h5 ]"
check "merge confirms both shards against their journals" "$fp merge $tmp/m.h5 $tmp/s0.h5 $tmp/s1.h5 | grep -q '2 confirmed run by run against their journals'"
# Run 6's record replaced by a valid record of another flight: the journal no longer matches.
$py $tools/journal_edit.py $tmp/s0.h5.journal replace 6
check "merge refuses a shard whose journal disagrees with it, writing nothing" "! $fp merge $tmp/m2.h5 $tmp/s0.h5 $tmp/s1.h5 2> $tmp/err.txt && grep -q 's0.h5 and .*s0.h5.journal disagree on run 6' $tmp/err.txt && [ ! -e $tmp/m2.h5 ] && [ -z \"\$(ls $tmp | grep m2.h5)\" ]"
check "replay refuses the run too" "! $fp replay $tmp/s0.h5 6 --out $tmp/r6.h5 2> $tmp/err.txt && grep -q 'disagree on run 6' $tmp/err.txt"

# SIGTERM and SIGINT: the batch in flight is finished and kept, the exit status says which.
interrupt() {  # SIGNAL NAME STATUS
  # footprint itself in the background (not the function run, whose pid would be a subshell's)
  ( $fp run $camp --runs 64 --quiet --out $tmp/$2.h5 --threads 1 > $tmp/$2.out 2>&1 & echo $! > $tmp/$2.pid; wait $!; echo $? > $tmp/$2.rc ) &
  local n
  for i in $(seq 300); do n=$(grep -c '^R' $tmp/$2.h5.journal 2>/dev/null) || true; [ "${n:-0}" -ge 8 ] && break; sleep 0.1; done
  kill -$1 "$(cat $tmp/$2.pid)"; wait
  [ "$(cat $tmp/$2.rc)" = "$3" ] && grep -q "interrupted (SIG$1)" $tmp/$2.out && [ -e $tmp/$2.h5 ] || return 1
  local kept; kept=$(grep -c '^R' $tmp/$2.h5.journal)
  [ "$kept" -ge 8 ] && [ "$kept" -lt 64 ] || return 1
  run --out $tmp/$2.h5 --resume > /dev/null && same $tmp/ref.h5 $tmp/$2.h5
}
check "SIGTERM: exit 143, the finished runs kept, --resume gives the uninterrupted results" "interrupt TERM term 143"
check "SIGINT: exit 130, the finished runs kept, --resume gives the uninterrupted results" "interrupt INT int 130"

# A full disk: a file-size limit (no privileges needed) fails the journal, then the results file.
limited() { ( trap '' XFSZ; ulimit -f "$1"; shift; exec "$@" ); }
check "the journal cannot be written: a clear error naming it" "! limited 200 $fp run $camp --runs 64 --quiet --out $tmp/df.h5 2> $tmp/err.txt && grep -q 'df.h5.journal: cannot write the journal (File too large); the runs recorded before are kept' $tmp/err.txt && [ ! -e $tmp/df.h5 ]"
check "the journal is valid up to its last complete record" "$py -c 'import sys; ls = open(sys.argv[1], \"rb\").read().split(b\"\\n\"); assert len(ls) > 5' $tmp/df.h5.journal"
check "the results file cannot be written: a clear error naming it, nothing under the final name" "! limited 1000 $fp run $camp --runs 64 --quiet --out $tmp/df.h5 --resume 2> $tmp/err.txt && grep -q 'df.h5: cannot write the output (HDF5: .*df.h5.partial: File too large); nothing was written under that name' $tmp/err.txt && [ ! -e $tmp/df.h5 ] && [ ! -e $tmp/df.h5.partial ] && [ \$(wc -l < $tmp/err.txt) -le 2 ]"
check "with space again, --resume finishes identically" "run --out $tmp/df.h5 --resume > /dev/null && same $tmp/ref.h5 $tmp/df.h5"
# A real full file system (ENOSPC), when this test may mount one.
mkdir -p $tmp/mnt
if [ "$(id -u)" = 0 ] && mount -t tmpfs -o size=256k tmpfs $tmp/mnt 2>/dev/null; then
  mnt=$tmp/mnt
  check "a full tmpfs: the journal error names the device's reason" "! run --out $mnt/t.h5 2> $tmp/err.txt && grep -q 't.h5.journal: cannot write the journal (No space left on device)' $tmp/err.txt && [ ! -e $mnt/t.h5 ]"
  mount -o remount,size=8m $mnt
  check "space freed: --resume finishes identically" "run --out $mnt/t.h5 --resume > /dev/null 2>&1 && same $tmp/ref.h5 $mnt/t.h5"
else
  echo "note: not root or no tmpfs mount here: the real full-disk case is not run (the size-limit cases are)"
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
