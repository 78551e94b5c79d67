#!/bin/bash
# A stopped explicit run resumed from its checkpoint gives the same stages,
# bit for bit, as the run done in one go; a checkpoint that does not fit is
# refused with a message naming why, never used.
#   check_resume.sh <grainczm> <tests/cli folder>
set -uo pipefail
grainczm=$1 prm=$2
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
on2() { mpirun --oversubscribe -np 2 "$grainczm" run "$@"; }
fail() { echo "check_resume: $*"; exit 1; }
# expect_error <regex> <command...>: exit status 1 and the message.
expect_error() {
  local regex=$1; shift
  local output status
  output=$("$@" 2>&1); status=$?
  [ "$status" -ne 0 ] || fail "'$*' succeeded, expected an error matching '$regex'"
  grep -Eq "grainczm: error: .*$regex" <<< "$output" ||
    fail "'$*': no message matching '$regex' in: $output"
}
straight=output/test_resume_straight stopped=output/test_resume
rm -rf "$straight" "$stopped"
on2 "$prm/run_resume_straight.prm" > /dev/null || fail "the straight run failed"
expect_error "holds no checkpoint" on2 "$prm/run_resume_rest.prm"
on2 "$prm/run_resume_first.prm" > /dev/null || fail "the first part failed"
grep -q "Stopped after Run/Maximum steps = 3 stages" "$stopped/log.txt" ||
  fail "the first part did not stop after 3 stages"
# What does not fit: other physics, another process count, a damaged file,
# another checkpoint format or binary layout.
expect_error "Explicit/Mass scaling = '50' \\(the checkpoint's: '100'\\)" \
  on2 "$prm/run_resume_changed.prm"
expect_error "resume on as many MPI processes" \
  "$grainczm" run "$prm/run_resume_rest.prm"
cp -r "$stopped/checkpoint" "$stopped/checkpoint.kept"
truncate -s 1000 "$stopped/checkpoint/process-1-of-2.bin"
expect_error "process-1-of-2.bin' (is not a readable|cannot be read)" \
  on2 "$prm/run_resume_rest.prm"
# A checkpoint of another format, or of a build with another binary layout.
rm -rf "$stopped/checkpoint" && cp -r "$stopped/checkpoint.kept" "$stopped/checkpoint"
sed -i '1s/format [0-9]*/format 1/' "$stopped/checkpoint/process-0-of-2.bin" "$stopped/checkpoint/process-1-of-2.bin"
expect_error "is a checkpoint of format 1, written by another version of grainczm; this one reads format [0-9]+" \
  on2 "$prm/run_resume_rest.prm"
rm -rf "$stopped/checkpoint" && cp -r "$stopped/checkpoint.kept" "$stopped/checkpoint"
sed -i '2s/boost archive [0-9]*/boost archive 999/' "$stopped/checkpoint/process-0-of-2.bin" "$stopped/checkpoint/process-1-of-2.bin"
expect_error "was written by a build whose binary layout differs \\(boost archive 999" \
  on2 "$prm/run_resume_rest.prm"
rm -rf "$stopped/checkpoint" && mv "$stopped/checkpoint.kept" "$stopped/checkpoint"
# The resumed run: the same table as the straight one, byte for byte.
resumed=$(on2 "$prm/run_resume_rest.prm" 2>&1) || fail "the resumed run failed: $resumed"
# Its first progress line shows the restored state: stage 3's stress (from
# its table row) and its cracks (from the first part's log line).
stress3=$(awk -F, 'NR == 4 { printf "%.4g", $3 * 1e-6 }' "$stopped/statistics.csv")
cracks3=$(grep -o "^stage    3 .*points softening [0-9]*, broken [0-9]*" "$stopped/log.txt" |
  grep -o "points softening [0-9]*, broken [0-9]*")
first=$(grep -m1 "^stage 4 of 6" <<< "$resumed")
grep -qF "; last $stress3 MPa" <<< "$first" ||
  fail "the first progress line after the resume does not show stage 3's $stress3 MPa: $first"
grep -qF "; $cracks3;" <<< "$first" ||
  fail "the first progress line after the resume does not show stage 3's '$cracks3': $first"
grep -q "Resumed from the checkpoint of stage 3" "$stopped/log.txt" ||
  fail "the log does not say it resumed"
cmp "$straight/statistics.csv" "$stopped/statistics.csv" ||
  fail "the resumed run's statistics differ from the straight run's"
[ "$(wc -l < "$stopped/statistics.csv")" -eq 7 ] || fail "not 6 stages"
# Cracks formed before the stop (the state that had to be carried over).
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 4 && $c["points_intact"] >= 1456 { exit 1 }' "$stopped/statistics.csv" ||
  fail "no interface had cracked by stage 3: the test would not test the history"
# (`grainczm resume` is `run` with Run/Resume = true.)
expect_error "ended at stage \\(explicit\\) or step \\(implicit\\) 6; there is nothing to resume" \
  mpirun --oversubscribe -np 2 "$grainczm" resume "$prm/run_resume_first.prm"
echo "resumed run identical to the straight one: $(wc -l < "$stopped/statistics.csv") lines"
