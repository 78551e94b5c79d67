# Sourced by the resume tests of explicit runs: stop_explicit_run <grainczm>
# <run file> <output folder> <stages> runs the file into the folder for that
# many stages (first.prm) and writes rest.prm, which resumes it to the end;
# fail() is the caller's.
stop_explicit_run() {
  local grainczm=$1 run_file=$2 out=$3 stages=$4
  rm -rf "$out" && mkdir -p "$out"
  cat > "$out/first.prm" <<PRM
include $(realpath "$run_file")
subsection Run
  set Maximum steps    = $stages
  set Output directory = $out
end
PRM
  cat > "$out/rest.prm" <<PRM
include first.prm
subsection Run
  set Maximum steps = 0
  set Resume        = true
end
PRM
  "$grainczm" run "$out/first.prm" > /dev/null || fail "the first part failed"
  grep -q "Stopped after Run/Maximum steps = $stages stages" "$out/log.txt" ||
    fail "the first part did not stop after $stages stages"
}
