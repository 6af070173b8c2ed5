#!/usr/bin/env bash
# Link-time checks of the no_std crate on thumbv7em-none-eabihf (Cortex-M4F, single-precision
# FPU). host-sim/link-check is a staticlib that calls the crate's evaluation API, built with
# fat LTO and panic = "abort", so its one object file holds exactly the reachable code.
#  1. No double-precision soft-float routine is referenced. Checked names (ARM EABI, libgcc):
#     __aeabi_dadd __aeabi_dsub __aeabi_drsub __aeabi_dmul __aeabi_ddiv __aeabi_dcmp{eq,lt,le,ge,gt,un}
#     __aeabi_d2{f,iz,uiz,lz,ulz} __aeabi_{f,i,ui,l,ul}2d __adddf3 __subdf3 __muldf3 __divdf3
#     __{eq,ne,lt,le,gt,ge,unord}df2 __extendsfdf2 __truncdfsf2 __fix{,uns}df{si,di}
#     __float{,un}{si,di}df __powidf2
#  2. No panicking path is reachable: the probe's panic handler calls the undefined symbol
#     vrs_monitor_panic_path_is_reachable, which survives only if something can panic.
# Usage: .ci/check-link.sh [--expect-panic]  (the flag inverts check 2, to demonstrate it).
set -euo pipefail
cd "$(dirname "$0")/.."
expect_panic=0
[ "${1:-}" = "--expect-panic" ] && expect_panic=1
sysroot=$(rustc --print sysroot)
bin=$(dirname "$(find "$sysroot" -name llvm-nm -type f | head -n 1)")
if [ ! -x "$bin/llvm-nm" ]; then
  rustup component add llvm-tools >/dev/null
  bin=$(dirname "$(find "$sysroot" -name llvm-nm -type f | head -n 1)")
fi
(cd host-sim/link-check && cargo build --quiet --release --target thumbv7em-none-eabihf ${VRS_LINK_CHECK_FEATURES:+--features "$VRS_LINK_CHECK_FEATURES"})
lib=host-sim/link-check/target/thumbv7em-none-eabihf/release/libvrs_link_check.a
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
member=$("$bin/llvm-ar" t "$lib" | grep '^vrs_link_check-' | head -n 1)
(cd "$work" && "$bin/llvm-ar" x "$OLDPWD/$lib" "$member")
undefined=$("$bin/llvm-nm" --undefined-only "$work/$member" | awk '{print $NF}' | sort -u)
pattern='^(__aeabi_(d(add|sub|rsub|mul|div|cmp[a-z]+|2[a-z]+)|(f|i|ui|l|ul)2d)|__(add|sub|mul|div)df3|__(eq|ne|lt|le|gt|ge|unord)df2|__extendsfdf2|__truncdfsf2|__fix(uns)?df[sd]i|__float(un)?[sd]idf|__powidf2)$'
status=0
doubles=$(printf '%s\n' "$undefined" | grep -E "$pattern" || true)
if [ -n "$doubles" ]; then
  echo "FAIL: double-precision soft-float routines referenced:"; echo "$doubles"; status=1
else
  echo "ok: no double-precision soft-float routine referenced"
fi
if printf '%s\n' "$undefined" | grep -qx vrs_monitor_panic_path_is_reachable; then
  if [ $expect_panic = 1 ]; then echo "ok: the deliberate panicking path was detected"; else echo "FAIL: a panicking path is reachable from the evaluation API"; status=1; fi
else
  if [ $expect_panic = 1 ]; then echo "FAIL: the deliberate panicking path was not detected"; status=1; else echo "ok: no panicking path reachable"; fi
fi
echo "undefined symbols of the LTO object: $(printf '%s ' $undefined)"
"$bin/llvm-size" "$work/$member" | tail -n 1 | awk '{print "size of the LTO object: text " $1 " B, data " $2 " B, bss " $3 " B"}'
exit $status
