#!/usr/bin/env bash
# Link-time checks of the no_std crate on thumbv7em-none-eabihf (Cortex-M4F, single-precision
# FPU). host-sim/link-check is a staticlib that calls the crate's evaluation API, and ffi/ the
# C ABI firmware links; both built with fat LTO and panic = "abort", so each one object file
# holds exactly the reachable code.
#  1. No double-precision soft-float routine is referenced. Checked names (ARM EABI, libgcc):
#     __aeabi_dadd __aeabi_dsub __aeabi_drsub __aeabi_dmul __aeabi_ddiv __aeabi_dcmp{eq,lt,le,ge,gt,un}
#     __aeabi_d2{f,iz,uiz,lz,ulz} __aeabi_{f,i,ui,l,ul}2d __adddf3 __subdf3 __muldf3 __divdf3
#     __{eq,ne,lt,le,gt,ge,unord}df2 __extendsfdf2 __truncdfsf2 __fix{,uns}df{si,di}
#     __float{,un}{si,di}df __powidf2
#  2. No panicking path is reachable: the probe's panic handler calls the undefined symbol
#     vrs_monitor_panic_path_is_reachable, which survives only if something can panic.
#  3. The firmware builds carry only what flies: the C ABI and the firmware image build
#     vrs-monitor with its default features (no model-api, comparison-models, blade-element),
#     and no name of the comparison models or the blade-element model is in their code or
#     (the image) its debug information; the probe built with `ground-models` shows the names
#     are found when the code is there.
# The probe is checked three ways: the firmware's façade (default), with `model-api`, and with
# `ground-models` (the whole ground API); $VRS_LINK_CHECK_FEATURES adds features to each.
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
# check_lib DIR LIB MEMBER_PREFIX WHAT: the checks on one staticlib built in DIR.
check_lib() {
  local dir=$1 lib=$2 prefix=$3 what=$4
  local work member undefined doubles st=0
  work=$(mktemp -d)
  member=$("$bin/llvm-ar" t "$dir/$lib" | grep "^$prefix" | head -n 1)
  (cd "$work" && "$bin/llvm-ar" x "$OLDPWD/$dir/$lib" "$member")
  undefined=$("$bin/llvm-nm" --undefined-only "$work/$member" | awk '{print $NF}' | sort -u)
  doubles=$(printf '%s\n' "$undefined" | grep -E "$pattern" || true)
  if [ -n "$doubles" ]; then
    echo "FAIL ($what): double-precision soft-float routines referenced:"; echo "$doubles"; st=1
  else
    echo "ok ($what): no double-precision soft-float routine referenced"
  fi
  if printf '%s\n' "$undefined" | grep -qx vrs_monitor_panic_path_is_reachable; then
    if [ $expect_panic = 1 ]; then echo "ok ($what): the deliberate panicking path was detected"; else echo "FAIL ($what): a panicking path is reachable"; st=1; fi
  else
    if [ $expect_panic = 1 ]; then echo "FAIL ($what): the deliberate panicking path was not detected"; st=1; else echo "ok ($what): no panicking path reachable"; fi
  fi
  echo "undefined symbols of the LTO object ($what): $(printf '%s ' $undefined)"
  "$bin/llvm-size" "$work/$member" | tail -n 1 | awk -v w="$what" '{print "size of the LTO object (" w "): text " $1 " B, data " $2 " B, bss " $3 " B"}'
  rm -rf "$work"
  return $st
}
pattern='^(__aeabi_(d(add|sub|rsub|mul|div|cmp[a-z]+|2[a-z]+)|(f|i|ui|l|ul)2d)|__(add|sub|mul|div)df3|__(eq|ne|lt|le|gt|ge|unord)df2|__extendsfdf2|__truncdfsf2|__fix(uns)?df[sd]i|__float(un)?[sd]idf|__powidf2)$'
status=0
extra=${VRS_LINK_CHECK_FEATURES:-}
for set in "" model-api ground-models; do
  features=$(printf '%s,%s' "$set" "$extra" | sed 's/^,//; s/,$//')
  (cd host-sim/link-check && cargo build --quiet --release --target thumbv7em-none-eabihf ${features:+--features "$features"})
  check_lib host-sim/link-check target/thumbv7em-none-eabihf/release/libvrs_link_check.a vrs_link_check- "probe${features:+, $features}" || status=1
  [ $expect_panic = 1 ] && break
done
# The C ABI (ffi/), as firmware links it; not with the probe's deliberate faults.
if [ $expect_panic = 0 ]; then
  cfeatures=$(printf '%s' "$extra" | sed 's/demo-faults//; s/^,//; s/,$//')
  (cd ffi && cargo build --quiet --release --target thumbv7em-none-eabihf ${cfeatures:+--features "$cfeatures"})
  check_lib ffi target/thumbv7em-none-eabihf/release/libvrs_monitor_ffi.a vrs_monitor_ffi- "C ABI" || status=1

  # 3. Only what flies.
  ground='(inflow[^ ]*models|bemt|johnson2005|Johnson2005|Leishman|Young|Johnson1980|finite_state)'
  for dir in ffi host-sim/firmware; do
    if (cd $dir && cargo tree -e features -i vrs-monitor --target thumbv7em-none-eabihf --prefix none) | grep -E 'feature "(model-api|comparison-models|blade-element)"'; then
      echo "FAIL ($dir): vrs-monitor is built with a ground-study feature"; status=1
    else
      echo "ok ($dir): vrs-monitor built with its default (firmware) features"
    fi
  done
  work=$(mktemp -d)
  member=$("$bin/llvm-ar" t ffi/target/thumbv7em-none-eabihf/release/libvrs_monitor_ffi.a | grep '^vrs_monitor_ffi-' | head -n 1)
  (cd "$work" && "$bin/llvm-ar" x "$OLDPWD/ffi/target/thumbv7em-none-eabihf/release/libvrs_monitor_ffi.a" "$member")
  if "$bin/llvm-nm" --demangle "$work/$member" | grep -E "$ground"; then
    echo "FAIL (C ABI): ground-study code in the library"; status=1
  else
    echo "ok (C ABI): no comparison-model or blade-element code in the library"
  fi
  rm -rf "$work"
  (cd host-sim/firmware && cargo build --quiet --release --target-dir target/full)
  elf=host-sim/firmware/target/full/thumbv7em-none-eabihf/release/vrs-firmware
  work=$(mktemp -d)
  "$bin/llvm-objcopy" --dump-section .debug_str="$work/debug_str" "$elf" "$work/elf"
  if tr '\0' '\n' < "$work/debug_str" | grep -E "$ground" | head -3 | grep .; then
    echo "FAIL (firmware image): ground-study code in the image's debug information"; status=1
  elif ! tr '\0' '\n' < "$work/debug_str" | grep "vrs_monitor" > /dev/null; then
    echo "FAIL (firmware image): no debug information to check"; status=1
  else
    echo "ok (firmware image): no comparison-model or blade-element name in its debug information"
  fi
  rm -rf "$work"
  # The same searches find the names where the code is: the probe with ground-models.
  work=$(mktemp -d)
  (cd host-sim/link-check && cargo build --quiet --release --target thumbv7em-none-eabihf --features ground-models)
  member=$("$bin/llvm-ar" t host-sim/link-check/target/thumbv7em-none-eabihf/release/libvrs_link_check.a | grep '^vrs_link_check-' | head -n 1)
  (cd "$work" && "$bin/llvm-ar" x "$OLDPWD/host-sim/link-check/target/thumbv7em-none-eabihf/release/libvrs_link_check.a" "$member")
  if "$bin/llvm-nm" --demangle "$work/$member" | grep -E "$ground" > /dev/null; then
    echo "ok (control): the search finds the ground-study code in the probe built with it"
  else
    echo "FAIL (control): the search did not find the ground-study code in the probe built with it"; status=1
  fi
  rm -rf "$work"
fi
exit $status
