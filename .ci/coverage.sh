#!/usr/bin/env bash
# Line and region coverage of the firmware build's source — src/ as the default features compile
# it: the monitor's façade and the layers it uses — from the crate's tests, by rustc's
# `-C instrument-coverage` and the toolchain's llvm-tools (llvm-profdata, llvm-cov; no other
# tool). The tests build the crate with the ground features too; the files only those features
# compile (the blade-element model, the comparison models) are left out of the figures. Lines
# under a `cfg(feature = ...)` inside a firmware file count as they are built for the tests.
#
# Every line left uncovered must be listed in .ci/coverage-exceptions.txt as `file | code | reason`
# (the code trimmed, so the list survives edits that only move lines): the step fails on an
# uncovered line the list lacks, and on a listed line that is now covered or gone.
# Branch coverage: stable rustc does not give it (`-Z coverage-options=branch` is nightly-only);
# region coverage is reported instead.
#
# Usage: bash .ci/coverage.sh            (report, then compare with the list)
#        bash .ci/coverage.sh --list     (print the uncovered lines in the list's format)
# .ci/run does not call it until .ci/coverage-exceptions.txt lists every uncovered line.
set -euo pipefail
cd "$(dirname "$0")/.."
bin="$(rustc --print sysroot)/lib/rustlib/x86_64-unknown-linux-gnu/bin"
out="$PWD/target/coverage"
rm -rf "$out/profraw"
mkdir -p "$out/profraw"
# The crate's tests but the three that check the f64 reference and the generated tables against
# each other at length (random_configs, rvm_reference, table_accuracy: minutes each, and no
# firmware line that the others leave uncovered).
tests=()
for f in tests/*.rs; do
  n=$(basename "$f" .rs)
  case "$n" in random_configs | rvm_reference | table_accuracy) continue ;; esac
  tests+=(--test "$n")
done
export RUSTFLAGS="-C instrument-coverage"
export LLVM_PROFILE_FILE="$out/profraw/%p-%m.profraw"
cargo test -q -p vrs-monitor --target-dir "$out/build" "${tests[@]}" >/dev/null
objects=()
while IFS= read -r f; do objects+=(--object "$f"); done < <(
  cargo test -q -p vrs-monitor --target-dir "$out/build" "${tests[@]}" --no-run --message-format=json |
    python3 -c 'import json, sys
for line in sys.stdin:
    m = json.loads(line)
    if m.get("reason") == "compiler-artifact" and m.get("profile", {}).get("test") and m.get("executable"):
        print(m["executable"])')
"$bin/llvm-profdata" merge -sparse "$out"/profraw/*.profraw -o "$out/tests.profdata"
# The firmware build's files: src/ less what only the ground features compile.
ignore='(/\.cargo/|/rustc/|tables/gen/|host-sim/|/tests/|src/bemt/|src/inflow/models\.rs)'
cov=("$bin/llvm-cov")
if [ "${1:-}" != "--list" ]; then
  "${cov[@]}" report --instr-profile "$out/tests.profdata" "${objects[@]}" --ignore-filename-regex "$ignore" |
    sed -e "s|$PWD/||"
fi
# Uncovered lines as `file | code`, from the lcov export (DA:line,count).
"${cov[@]}" export --format=lcov --instr-profile "$out/tests.profdata" "${objects[@]}" \
  --ignore-filename-regex "$ignore" >"$out/lcov.info"
python3 - "$out/lcov.info" "$PWD" "${1:-}" <<'PY'
import sys
lcov, root, mode = sys.argv[1], sys.argv[2] + "/", sys.argv[3]
uncovered, lines_total, lines_hit, file = [], 0, 0, None
for line in open(lcov):
    line = line.strip()
    if line.startswith("SF:"):
        file = line[3:].replace(root, "")
        src = open(line[3:]).read().split("\n")
    elif line.startswith("DA:"):
        n, count = line[3:].split(",")[:2]
        lines_total += 1
        if int(count) > 0:
            lines_hit += 1
        else:
            uncovered.append((file, src[int(n) - 1].strip()))
print(f"lines: {lines_hit} of {lines_total} covered ({100 * lines_hit / max(lines_total, 1):.2f} %), {len(uncovered)} uncovered")
if mode == "--list":
    for f, code in uncovered:
        print(f"{f} | {code} | REASON")
    sys.exit(0)
listed = {}
for row in open(".ci/coverage-exceptions.txt"):
    if row.strip() and not row.startswith("#"):
        f, code, reason = (p.strip() for p in row.split(" | ", 2))
        listed[(f, code)] = listed.get((f, code), 0) + 1
found = {}
for k in uncovered:
    found[k] = found.get(k, 0) + 1
new = [k for k in found if found[k] > listed.get(k, 0)]
stale = [k for k in listed if listed[k] > found.get(k, 0)]
for f, code in new:
    print(f"FAIL: uncovered and not in .ci/coverage-exceptions.txt: {f}: {code}")
for f, code in stale:
    print(f"FAIL: listed in .ci/coverage-exceptions.txt but covered or gone: {f}: {code}")
sys.exit(1 if new or stale else 0)
PY
