#!/usr/bin/env bash
# Runs every fuzz harness in turn, each until 10 million executions or SECONDS seconds
# (default 1800), on a working corpus seeded from tests/fuzz/corpus (the committed seeds
# stay small), and prints one line per harness: executions, seconds, corpus size, and
# findings (crash inputs in build/fuzz/findings/<parser>/; copy each into the committed
# corpus once it is fixed, so the ordinary suite replays it).
#   usage: scripts/fuzz-all.sh [SECONDS] [PARSER...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-1800}"
shift || true
bin=build/fuzz/bin
[[ -d "$bin" ]] || { echo "fuzz-all: build the harnesses first: cmake --preset fuzz && cmake --build --preset fuzz" >&2; exit 2; }
parsers=("$@")
if [[ ${#parsers[@]} -eq 0 ]]; then
  for d in tests/fuzz/corpus/*/; do parsers+=("$(basename "$d")"); done
fi
printf '%-16s %12s %8s %8s %s\n' parser executions seconds corpus findings
for p in "${parsers[@]}"; do
  [[ -x "$bin/fuzz_$p" ]] || { echo "fuzz-all: no harness fuzz_$p in $bin" >&2; exit 2; }
  work="build/fuzz/corpus/$p"
  findings="build/fuzz/findings/$p"
  mkdir -p "$work" "$findings"
  cp -n tests/fuzz/corpus/"$p"/* "$work"/ 2>/dev/null || true
  dict=()
  [[ -f "tests/fuzz/dict/$p.dict" ]] && dict=("-dict=tests/fuzz/dict/$p.dict")
  log="build/fuzz/findings/$p.log"
  start=$(date +%s)
  "$bin/fuzz_$p" "$work" "${dict[@]}" -runs=10000000 -max_total_time="$seconds" \
    -artifact_prefix="$findings/" -print_final_stats=1 -close_fd_mask=3 >"$log" 2>&1 || true
  took=$(( $(date +%s) - start ))
  runs=$(grep -oE 'stat::number_of_executed_units: *[0-9]+' "$log" | grep -oE '[0-9]+$' || echo "?")
  # Crashes, leaks, out-of-memory and timeouts; a "slow unit" is only a note.
  printf '%-16s %12s %8s %8s %s\n' "$p" "$runs" "$took" "$(ls "$work" | wc -l)" \
    "$(ls "$findings" | grep -cE '^(crash|leak|oom|timeout)-' || true)"
done
