#!/usr/bin/env bash
# The tests of the gcd tool, one case per ctest test:
#   test_gcd.sh GCD DATA_DIR VIEWER_DIR WORK_DIR CASE [MESH]
# GCD is the program, DATA_DIR the bundled meshes (data/), VIEWER_DIR tools/viewer (its
# node_modules installed by scripts/install_viewer.sh), WORK_DIR a folder of its own; MESH
# the mesh the viewer case shows.
set -euo pipefail
gcd=$1 data=$2 viewer=$3 work=$4 case=$5
schema="$(dirname "$0")/../decomposition.schema.json"
rm -rf "$work" && mkdir -p "$work" && cd "$work"

fail() { echo "FAILED: $*" >&2; exit 1; }
expect_code() {  # expect_code CODE COMMAND...: runs COMMAND, fails unless it exits with CODE
  local expected=$1; shift
  local code=0
  "$@" > out.txt 2> err.txt || code=$?
  [ "$code" -eq "$expected" ] || { cat out.txt err.txt; fail "$* exited with $code, not $expected"; }
}
lines() { wc -l < "$1" | tr -d ' '; }

case "$case" in
decompose)
  expect_code 0 "$gcd" decompose "$data/t_junction.off" -o tj
  grep -q "8178 faces, 2 parts" out.txt || fail "not the 2 parts of the T: $(cat out.txt)"
  for f in tj.seg tj.ply tj.json tj.glb; do [ -s "$f" ] || fail "$f not written"; done
  [ "$(lines tj.seg)" -eq 8178 ] || fail "tj.seg has not a line per face"
  [ "$(sort -u tj.seg | wc -l)" -eq 2 ] || fail "tj.seg has not 2 labels"
  ls -a | grep -q partial && fail "a temporary file was left"
  [ -s err.txt ] && fail "stderr is not a terminal, yet something was written there: $(cat err.txt)"
  ;;
outputs)  # the JSON against its schema, the glTF file through the Khronos validator and read back
  expect_code 0 "$gcd" --quiet decompose "$data/t_junction.off" -o tj --overlapping
  expect_code 0 "$gcd" --quiet decompose "$data/elbow.off" -o elbow
  expect_code 0 node "$viewer/test/validate_outputs.mjs" "$schema" tj elbow
  cat out.txt
  ;;
json)
  expect_code 0 "$gcd" decompose "$data/t_junction.off" -o tj --json --samples 300 --seed 7
  python3 - <<'PY'
import json
summary = json.loads(open("out.txt").read())
assert summary["parts"] == 2 and summary["faces"] == 8178, summary
assert summary["outputs"]["json"] == "tj.json", summary
document = json.load(open("tj.json"))
assert document["parameters"]["samples"] == 300 and document["parameters"]["seed"] == 7, document["parameters"]
assert document["statistics"]["samples"] > 0
print("summary:", summary)
PY
  # each option reaches the pipeline: without joint pricing no part pays for a joint, and the
  # overlapping cover and the unrefined boundaries give other labels than the default
  expect_code 0 "$gcd" --quiet decompose "$data/t_junction.off" -o default
  expect_code 0 "$gcd" --quiet decompose "$data/t_junction.off" -o free_joints --no-joint-pricing
  expect_code 0 "$gcd" --quiet decompose "$data/t_junction.off" -o unrefined --no-boundary-refinement
  python3 - <<'PY'
import json
joint_costs = lambda prefix: [part["joint_cost"] for part in json.load(open(prefix + ".json"))["parts"]]
assert max(joint_costs("default")) > 0, joint_costs("default")
assert max(joint_costs("free_joints")) == 0, joint_costs("free_joints")
assert json.load(open("free_joints.json"))["parameters"]["joint_pricing"] is False
assert json.load(open("unrefined.json"))["parameters"]["boundary_refinement"] is False
PY
  cmp -s default.seg unrefined.seg && fail "--no-boundary-refinement changed nothing"
  true
  ;;
exit_codes)
  expect_code 1 "$gcd" decompose missing.off
  grep -q "missing.off" err.txt || fail "the missing file is not named"
  printf 'OFF\n3 1 0\n0 0 0\n1 0 0\n' > truncated.off
  expect_code 1 "$gcd" decompose truncated.off
  expect_code 2 "$gcd" decompose
  expect_code 2 "$gcd" decompose "$data/t_junction.off" --samples -3
  expect_code 2 "$gcd" frobnicate
  expect_code 3 "$gcd" decompose "$data/t_junction.off" -o /nonexistent/folder/tj
  expect_code 1 "$gcd" measure "$data/elbow.off" truncated.off
  expect_code 0 "$gcd" --help
  grep -q "Exit codes" out.txt || fail "--help does not document the exit codes"
  ;;
interrupt)  # SIGINT stops a run through the library's callback, with no output written
  "$gcd" decompose "$data/t_junction.off" -o tj --samples 4000 > out.txt 2> err.txt &
  pid=$!
  sleep 1
  kill -INT "$pid"
  code=0; wait "$pid" || code=$?
  [ "$code" -eq 5 ] || fail "interrupted run exited with $code, not 5: $(cat err.txt)"
  ls tj.* 2>/dev/null && fail "an interrupted run wrote outputs"
  true
  ;;
progress)  # a bar on a terminal (script(1) gives the run one), nothing with --quiet
  script -qec "$gcd decompose $data/t_junction.off -o tj" /dev/null > terminal.txt
  grep -q "merging" terminal.txt || fail "no stage name on a terminal"
  grep -q "100%" terminal.txt || fail "the bar does not reach 100%"
  script -qec "$gcd --quiet decompose $data/t_junction.off -o tj" /dev/null > quiet.txt
  [ -s quiet.txt ] && fail "--quiet printed: $(cat quiet.txt)"
  true
  ;;
skeleton)
  expect_code 0 "$gcd" skeleton "$data/t_junction.off" -o tj.polylines.txt
  grep -q "branches: 3, junctions: 1" out.txt || fail "$(cat out.txt)"
  [ "$(lines tj.polylines.txt)" -eq 3 ] || fail "not 3 polylines"
  ;;
approximate)
  expect_code 0 "$gcd" --json approximate "$data/t_junction.off" -o tj_approximation.off --profiles 10 --control-points 200
  python3 -c "
import json; s = json.loads(open('out.txt').read())
assert s['profiles'] <= 10 and s['cylinders'] == 2 and s['hausdorff_percent'] is not None, s
print(s)"
  [ -s tj_approximation.off ] || fail "no approximation written"
  ;;
measure)
  expect_code 0 "$gcd" measure "$data/elbow.off" "$data/elbow_axis.polylines.txt" -o profiles.polylines.txt
  grep -q "cylindricity" out.txt || fail "$(cat out.txt)"
  [ -s profiles.polylines.txt ] || fail "no control profiles written"
  ;;
batch)  # failures recorded, not fatal; a second run skips what is done; half-written outputs run again
  mkdir meshes
  cp "$data/t_junction.off" "$data/elbow.off" meshes/
  printf 'not a mesh\n' > meshes/broken.off
  expect_code 6 "$gcd" batch meshes -o out --jobs 2
  [ "$(lines out/manifest.csv)" -eq 4 ] || fail "the manifest has not 3 meshes: $(cat out/manifest.csv)"
  grep -q '^broken,.*,failed,1,' out/manifest.csv || fail "broken.off not failed with exit code 1"
  grep -q '^t_junction,.*,ok,0,.*,8178,2,' out/manifest.csv || fail "t_junction not done"
  expect_code 6 "$gcd" batch meshes -o out --jobs 2
  grep -q "3 finished before, 0 to run" err.txt || fail "the second run ran again: $(cat err.txt)"
  rm out/.gcd-batch/elbow.record.json out/elbow.json  # as if killed while elbow was written
  expect_code 6 "$gcd" batch meshes -o out
  grep -q "2 finished before, 1 to run" err.txt || fail "$(cat err.txt)"
  grep -q "^ok elbow" err.txt || fail "elbow not run again"
  ;;
batch_killed)  # kill -9 half-way, start again: every mesh done once, no orphan left running
  mkdir meshes
  for i in 1 2 3; do cp "$data/t_junction.off" meshes/t$i.off; done
  "$gcd" batch meshes -o out --jobs 1 --samples 1500 2> first.txt &
  pid=$!
  for _ in $(seq 600); do [ -e out/.gcd-batch/t1.record.json ] && break; sleep 0.1; done
  kill -9 "$pid"; wait "$pid" || true
  sleep 0.5
  pgrep -f "$gcd --quiet --json decompose $work/meshes" > /dev/null && fail "a child outlived its batch"
  expect_code 0 "$gcd" batch meshes -o out --jobs 1 --samples 1500
  grep -q "3 meshes, [12] finished before" err.txt || fail "$(cat err.txt)"
  [ "$(lines out/manifest.csv)" -eq 4 ] || fail "$(cat out/manifest.csv)"
  [ "$(cut -d, -f1 out/manifest.csv | sort | uniq -d | wc -l)" -eq 0 ] || fail "a mesh twice in the manifest"
  [ "$(grep -c ',ok,0,' out/manifest.csv)" -eq 3 ] || fail "$(cat out/manifest.csv)"
  for i in 1 2 3; do [ "$(cat first.txt err.txt | grep -c "^ok t$i ")" -eq 1 ] || fail "t$i finished not once"; done
  ;;
batch_interrupted)  # SIGTERM stops the batch and its children, nothing recorded half-done
  mkdir meshes
  for i in 1 2; do cp "$data/t_junction.off" meshes/t$i.off; done
  "$gcd" batch meshes -o out --jobs 2 --samples 4000 2> first.txt &
  pid=$!
  for _ in $(seq 100); do grep -q "started t2" first.txt && break; sleep 0.1; done
  sleep 0.5
  kill -TERM "$pid"
  code=0; wait "$pid" || code=$?
  [ "$code" -eq 5 ] || fail "the interrupted batch exited with $code, not 5: $(cat first.txt)"
  ls out/.gcd-batch/*.record.json 2>/dev/null && fail "an interrupted mesh was recorded"
  pgrep -f "$gcd --quiet --json decompose $work/meshes" > /dev/null && fail "a child outlived its batch"
  expect_code 0 "$gcd" batch meshes -o out --jobs 2 --samples 300
  grep -q "0 finished before, 2 to run" err.txt || fail "$(cat err.txt)"
  ;;
viewer)  # the viewer page in headless Chromium: a colour per part, no console error
  expect_code 0 "$gcd" --quiet decompose "${6:?the mesh to view}" -o shape
  expect_code 0 "$gcd" view shape
  expect_code 0 node "$viewer/test/browser_test.mjs" shape_viewer/index.html shape.json screenshot.png
  cat out.txt
  ;;
*)
  fail "unknown case $case"
  ;;
esac
echo "passed: $case"
