#!/usr/bin/env bash
# The public surface of vrs-monitor's default (firmware) build, from rustdoc's output: every item
# rustdoc lists in all.html (structs, enums, traits, functions, constants, statics, type
# aliases; the modules' items included, methods and fields not). With --max N, fails when there
# are more than N.
set -euo pipefail
cd "$(dirname "$0")/.."
max=
[ "${1:-}" = "--max" ] && max=$2
RUSTDOCFLAGS="-D warnings" cargo doc --quiet -p vrs-monitor --no-deps --target-dir target/public-items
all=target/public-items/doc/vrs_monitor/all.html
count=$(grep -o '<li><a href="[^"#]*"' "$all" | wc -l)
echo "vrs-monitor, default features: $count public items (rustdoc's all.html):"
grep -o '<li><a href="[^"#]*"' "$all" | sed 's/.*href="//; s/"$//; s/\.html$//; s/\//::/g' | sort | tr '\n' ' '
echo
if [ -n "$max" ] && [ "$count" -gt "$max" ]; then
  echo "FAIL: more than $max public items"; exit 1
fi
