#!/usr/bin/env bash
# Builds the plugin in $2 against the ggtwin installed in the prefix $1 only, and checks
# that the installed ggtwin lists it and its own plugins; runs the driver-helper program
# built beside it (a stand-in Modbus device polled by a command thread).
set -euo pipefail
prefix=$1 src_dir=$2 work=$3
rm -rf "$work"
cmake -S "$src_dir" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
cmake --build "$work/build"
test -f "$work/build/plugins/libggtwin_plugin_out_of_tree_gripper.so"
# The installed executable must find the installed plugins (beside it) and, through
# GGTWIN_PLUGIN_PATH, the new one; LD_LIBRARY_PATH stays empty on purpose (RPATH).
list=$(env -u LD_LIBRARY_PATH GGTWIN_PLUGIN_PATH="$work/build/plugins" "$prefix/bin/ggtwin" plugins --json)
echo "$list"
grep -q '"name": "out_of_tree_gripper"' <<<"$list"
grep -q '"path": "'"$prefix"'/lib/ggtwin/plugins/libggtwin_plugin_kinematic_arm.so"' <<<"$list"
# The driver helpers: a stand-in Modbus device and the command thread, where installed.
if [ -f "$prefix/lib/libggtwin_hw_standin.a" ]; then
  "$work/build/standin_round_trip"
fi
echo "out-of-tree plugin built against $prefix and loaded"
