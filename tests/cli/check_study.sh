#!/bin/bash
# check_study.sh STUDY_DIR: the tiny study's outputs. Four cases, each with
# its case file holding its values and its disc's statistics; a results row
# per case with a splitting strength of a granite-like disc; more DoFs at 3
# than at 2 elements across a grain; the report's mesh sequence; the plot.
set -uo pipefail
d=$1
fail() { echo "check_study: $*"; exit 1; }
[ -f "$d/results.csv" ] || fail "no $d/results.csv"
rows=$(tail -n +2 "$d/results.csv" | wc -l)
[ "$rows" -eq 4 ] || fail "$rows result rows, expected 4"
header=$(head -1 "$d/results.csv")
column() { tr ',' '\n' <<< "$header" | grep -nx "$1" | cut -d: -f1; }
peak=$(column peak_MPa) wall=$(column wall_time_s)
[ -n "$peak" ] && [ -n "$wall" ] || fail "no peak_MPa or wall_time_s column in: $header"
tail -n +2 "$d/results.csv" | while IFS= read -r row; do
  p=$(cut -d, -f"$peak" <<< "$row") w=$(cut -d, -f"$wall" <<< "$row")
  # The recalibrated interfaces' mean f_t is a few MPa to tens of MPa; a
  # granite disc splits within that range.
  awk -v p="$p" -v w="$w" 'BEGIN { exit !(p > 3 && p < 60 && w > 0) }' ||
    fail "a case's BTS $p MPa or wall time $w s is not plausible: $row"
done || exit 1
for a in 2 3; do
  for b in 0.8 0.7; do
    c="$d/cases/elements_across_a_grain_${a}__local_damping_coefficient_${b}"
    grep -qx "  set Elements across a grain = $a" "$c/case.prm" || fail "$c/case.prm lacks its mesh value"
    grep -qx "  set Local damping coefficient = $b" "$c/case.prm" || fail "$c/case.prm lacks its damping value"
    [ -s "$c/brazilian/statistics.csv" ] || fail "no statistics of $c"
  done
done
dofs() { grep -Eo '[0-9]+ DoFs' "$d/cases/elements_across_a_grain_$1__local_damping_coefficient_0.8/brazilian/log.txt" | head -1 | cut -d' ' -f1; }
coarse=$(dofs 2) fine=$(dofs 3)
[ -n "$coarse" ] && [ -n "$fine" ] && [ "$fine" -gt "$coarse" ] ||
  fail "3 elements across a grain should give more DoFs than 2: $fine against $coarse"
grep -q "^## Mesh sequence" "$d/study.md" || fail "study.md has no mesh sequence"
grep -q "^### brazilian, Explicit/Local damping coefficient = 0.7" "$d/study.md" || fail "study.md has no sequence per damping value"
grep -Eq '^\| peak \(BTS for the disc\) MPa \| [0-9.]+ \| [0-9.]+ \| -?[0-9.e+-]+ \|  \|' "$d/study.md" || fail "no BTS change in the mesh sequence of study.md"
[ -s "$d/study.png" ] || fail "no study.png"
echo "study: 4 cases, BTS and wall time in every row, the mesh sequence and the plot"
