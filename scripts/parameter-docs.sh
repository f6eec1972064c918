#!/usr/bin/env bash
# Writes docs/parameters.md from the code that reads the parameters: one section per
# plugin found, each `ggtwin plugins --params NAME --markdown`. With --check it compares
# instead and fails on a difference (ctest runs it so); it skips (exit 77) where this
# build lacks a plugin the committed file documents, e.g. the ROS plugins.
# Usage: scripts/parameter-docs.sh [--check] [GGTWIN]   (default build/release/bin/ggtwin)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
check=false
if [ "${1:-}" = "--check" ]; then
  check=true
  shift
fi
ggtwin="${1:-$root/build/release/bin/ggtwin}"
doc="$root/docs/parameters.md"
err="$(mktemp)"
out="$(mktemp)"
trap 'rm -f "$err" "$out"' EXIT

# The plugin names from `ggtwin plugins --json` (one "name" line per plugin).
names="$("$ggtwin" plugins --json | sed -n 's/^ *"name": "\([^"]*\)",\{0,1\}$/\1/p')"
{
  cat <<'HEADER'
# Plugin parameters

Every key each plugin reads, with its type, default, unit and meaning, as
`ggtwin plugins --params NAME` prints them: the list is recorded from the plugin's own
`configure()` and each meaning is written where the key is read. This file is generated
by `scripts/parameter-docs.sh`, and a test fails when it and the code differ: change the
meaning at the read site and run the script again rather than editing here.

The unit comes from the key's suffix (`_m` metres, `_s` seconds, `_mps` m/s, `_radps`
rad/s, `_per_s` 1/s, `_n` newtons, `_px` pixels, ...); a key without one has none.
*required*: the key must be given; *none*: optional and absent unless given. What the
plugins do: [plugins.md](plugins.md).
HEADER
  for name in $names; do
    echo
    "$ggtwin" plugins --params "$name" --markdown 2>"$err"
    if [ -s "$err" ]; then
      cat "$err" >&2
      exit 1
    fi
  done
} >"$out"

if ! $check; then
  cp "$out" "$doc"
  echo "wrote $doc ($(echo "$names" | wc -w) plugins)"
  exit 0
fi
if cmp -s "$out" "$doc"; then
  echo "docs/parameters.md matches the plugins' code"
  exit 0
fi
missing=""
for documented in $(sed -n 's/^## \(.*\)$/\1/p' "$doc"); do
  echo "$names" | grep -qx "$documented" || missing="$missing $documented"
done
if [ -n "$missing" ]; then
  echo "skipped: this build lacks the plugins$missing that docs/parameters.md documents"
  exit 77
fi
diff -u "$doc" "$out" || true
echo "docs/parameters.md differs from the plugins' code: run scripts/parameter-docs.sh" >&2
exit 1
