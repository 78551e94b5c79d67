#!/usr/bin/env bash
# check_report_figures.sh REPORT_DIR: report.md links only the figures of
# the tests the suite ran (a UCS plot only beside a UCS test, a fracture
# picture only of a test folder that exists), and, where the machine has
# matplotlib, every linked figure was drawn.
set -euo pipefail
r=$1
links=$(grep -o '](\S*\.png)' "$r/report.md" | sed 's/^](//; s/)$//')
[ -n "$links" ] || { echo "no figure linked in $r/report.md" >&2; exit 1; }
drawn=0
/usr/bin/python3 -c "import matplotlib" 2> /dev/null && drawn=1
n=0
for f in $links; do
  n=$((n + 1))
  case $f in
    ucs_*) ls -d "$r"/ucs*/ > /dev/null 2>&1 || { echo "$f linked without a UCS test" >&2; exit 1; } ;;
    brazilian.png) ls -d "$r"/brazilian*/ > /dev/null 2>&1 || { echo "$f linked without a disc" >&2; exit 1; } ;;
    fracture_*) t=${f#fracture_}; t=${t%.png}
      [ -d "$r/$t" ] || { echo "$f linked, but no test folder $t" >&2; exit 1; } ;;
  esac
  if [ $drawn = 1 ] && [ ! -s "$r/$f" ]; then
    echo "$f linked but not drawn" >&2; exit 1
  fi
done
echo "report figures: $n linked, each of a test that ran"
