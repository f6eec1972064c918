#!/usr/bin/env bash
# The walk of docs/writing-a-gripper.md, from an empty folder: builds the gripper folder
# $2 against the ggtwin installed in the prefix $1 only,
# checks the description on the twin's generic gripper and on its own plugin against
# its datasheet, and runs the static household experiment with it (two objects, one
# attempt each, both loops), all with the installed ggtwin.
set -euo pipefail
prefix=$1 src_dir=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cmake -S "$src_dir" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build"
ggtwin() { env -u LD_LIBRARY_PATH GGTWIN_PLUGIN_PATH="$work/build/plugins" "$prefix/bin/ggtwin" "$@"; }

echo "== the description alone, on sim_gripper"
ggtwin gripper check "$src_dir/pinch/gripper.yaml"
echo "== the description on its own plugin"
ggtwin gripper check "$src_dir/pinch/gripper.yaml" --plugin pinch_gripper --json > "$work/check.json"
cat "$work/check.json"
grep -q '"plugin": "pinch_gripper"' "$work/check.json"

echo "== static household with the pinch gripper"
ggtwin run "$src_dir/static_household_pinch.yaml" --trials 1 --objects die,marker --threads 2 \
  --out "$work/run"
trials="$work/run/trials.jsonl"
test "$(wc -l < "$trials")" -eq 4 || { echo "expected 4 attempts in $trials"; cat "$trials"; exit 1; }
grep -q '"gripper": "pinch_gripper"' "$work/run/run.json" || { echo "the run did not use pinch_gripper"; cat "$work/run/run.json"; exit 1; }
echo "pinch gripper built against $prefix, checked, and run in static_household"
