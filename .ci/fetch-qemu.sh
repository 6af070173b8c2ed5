#!/usr/bin/env bash
# Puts qemu-system-arm (Debian's package, with the libraries it needs that this machine lacks)
# into target/qemu without installing it: `apt-get install qemu-system-arm` would replace the
# machine's newer qemu-utils. Prints the path of a wrapper that sets LD_LIBRARY_PATH.
# Usage: QEMU=$(bash .ci/fetch-qemu.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
cache=target/qemu
wrapper=$cache/qemu-system-arm
if [ ! -x "$wrapper" ] || ! "$wrapper" --version >/dev/null 2>&1; then
  rm -rf "$cache"
  mkdir -p "$cache/debs" "$cache/root"
  packages="qemu-system-arm qemu-system-common libfdt1 libcapstone4 libpmem1 librdmacm1 libibverbs1 libslirp0 libvdeplug2 libndctl6 libdaxctl1 libnl-3-200 libnl-route-3-200"
  (cd "$cache/debs" && apt-get download $packages >/dev/null 2>&1) || { apt-get update -qq >/dev/null && (cd "$cache/debs" && apt-get download $packages >/dev/null 2>&1); }
  for d in "$cache"/debs/*.deb; do dpkg -x "$d" "$cache/root"; done
  root=$(cd "$cache/root" && pwd)
  cat > "$wrapper" <<WRAP
#!/usr/bin/env bash
export LD_LIBRARY_PATH="$root/usr/lib/x86_64-linux-gnu:$root/lib/x86_64-linux-gnu\${LD_LIBRARY_PATH:+:\$LD_LIBRARY_PATH}"
exec "$root/usr/bin/qemu-system-arm" "\$@"
WRAP
  chmod +x "$wrapper"
  "$wrapper" --version >/dev/null
fi
echo "$(cd "$cache" && pwd)/qemu-system-arm"
