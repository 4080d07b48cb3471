#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs each Debian package of a complete build tree into a fresh minimal Debian 12 root with
# nothing but its declared dependencies (apt-get --no-install-recommends, from Debian's archive),
# reports what it pulls in, and runs its commands there:
#   test_deb_install.sh BUILD_DIR SOURCE_DIR VERSION CACHE_DIR
#   posturelab-cli      no libqt6*, qt6-*, libgl*, libegl*, libgbm*, mesa in what it pulls in;
#                       run on the packaged paper scene; --plots without the helper names the
#                       package posturelab
#   posturelab          (with the posturelab-cli it depends on) the workbench's --screenshot on
#                       the offscreen platform; posturelab-cli run --plots through the helper
#   python3-posturelab  import posturelab and a run of a scene
#   posturelab-dev      tests/consumer, built by g++ and cmake (installed after the closure was
#                       measured) against the packaged engine, runs a scene
# The base root (debootstrap --variant=minbase bookworm, ≈ 1 min) is made once and kept as a
# tarball in CACHE_DIR with the downloaded .debs (reruns download nothing new); every package
# gets its own fresh copy of it. Needs root (chroot, mount) and debootstrap
# (packaging/install-deps.sh). Every failed check is printed; exit 1 if any failed.
set -euo pipefail
build=$1 source=$2 version=$3 cache=$4
# The Debian archive this machine's apt uses (its bookworm entry, deb822 or one-line form), or
# POSTURELAB_DEBIAN_MIRROR: the fresh roots are made from the same archive apt installs from.
machine_mirror() {
  local file
  for file in /etc/apt/sources.list.d/*.sources; do
    [ -f "$file" ] || continue
    awk 'BEGIN { RS = ""; FS = "\n" }
         /(^|\n)Suites:[^\n]*bookworm([ \t]|\n|$)/ && /(^|\n)Types:[^\n]*deb([ \t]|\n|$)/ {
           for (i = 1; i <= NF; i++) if ($i ~ /^URIs:/) { split($i, f, /[ \t]+/); print f[2]; exit } }' "$file"
  done | head -n 1
  if [ -f /etc/apt/sources.list ]; then
    awk '$1 == "deb" && $0 ~ /[ \t]bookworm[ \t]/ { for (i = 2; i <= NF; i++) if ($i ~ /^[a-z]+:/) { print $i; exit } }' /etc/apt/sources.list
  fi
  return 0
}
mirror=${POSTURELAB_DEBIAN_MIRROR:-$(machine_mirror | head -n 1)}
[ -n "$mirror" ] || { echo "FAIL: no bookworm entry in this machine's apt sources (set POSTURELAB_DEBIAN_MIRROR)" >&2; exit 1; }

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
[ "$(id -u)" -eq 0 ] || { echo "FAIL: needs root (chroot and mount into the fresh roots)" >&2; exit 1; }
for tool in cpack debootstrap chroot mount; do
  command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (run packaging/install-deps.sh)" >&2; exit 1; }
done

work=$(mktemp -d)
mounts=()
# release_roots: unmounts what fresh mounted and removes the roots (--one-file-system: never
# through a mount that is still there, such as /dev).
release_roots() {
  local index
  for ((index = ${#mounts[@]} - 1; index >= 0; index--)); do umount -l "${mounts[index]}" 2>/dev/null || true; done
  mounts=()
  rm -rf --one-file-system "$work"/root-*
}
trap 'release_roots; rm -rf --one-file-system "$work"' EXIT

(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; echo "FAIL: cpack -G DEB" >&2; exit 1; }
arch=$(dpkg --print-architecture)
deb_of() { echo "$work/out/$1_${version}_${arch}.deb"; }
for package in posturelab-cli posturelab python3-posturelab posturelab-dev; do
  [ -f "$(deb_of "$package")" ] || { echo "FAIL: cpack wrote no $(basename "$(deb_of "$package")")" >&2; exit 1; }
done

# The base root, once: the tarball is remade when it is older than a week (the archive moves on).
mkdir -p "$cache/archives/partial"
base=$cache/bookworm-minbase.tar
if [ ! -s "$base" ] || [ -n "$(find "$base" -mtime +7)" ]; then
  echo "making the base root: debootstrap --variant=minbase bookworm $mirror"
  debootstrap --variant=minbase --cache-dir="$cache/archives" bookworm "$work/base" "$mirror" >"$work/debootstrap.log" 2>&1 ||
    { tail -20 "$work/debootstrap.log" >&2; echo "FAIL: debootstrap bookworm from $mirror" >&2; exit 1; }
  echo "deb $mirror bookworm main" >"$work/base/etc/apt/sources.list"
  cp /etc/resolv.conf "$work/base/etc/resolv.conf"
  chroot "$work/base" apt-get -q update >"$work/update.log" 2>&1 ||
    { cat "$work/update.log" >&2; echo "FAIL: apt-get update in the base root" >&2; exit 1; }
  chroot "$work/base" apt-get clean
  tar -C "$work/base" -cf "$base.tmp" . && mv "$base.tmp" "$base"
  rm -rf --one-file-system "$work/base"
fi

# fresh NAME: root= a new root from the base tarball, with /proc, /dev and the shared .deb
# cache, in place of the one before.
fresh() {
  release_roots
  root=$work/root-$1
  mkdir -p "$root"
  tar -C "$root" -xf "$base"
  cp /etc/resolv.conf "$root/etc/resolv.conf"
  mount -t proc proc "$root/proc" && mounts+=("$root/proc")
  mount --bind /dev "$root/dev" && mounts+=("$root/dev")
  mount --bind "$cache/archives" "$root/var/cache/apt/archives" && mounts+=("$root/var/cache/apt/archives")
  mkdir -p "$root/tmp/debs"
  cp "$source/scenes/paper.json" "$root/tmp/paper.json"
}
in_root() { local root=$1; shift; chroot "$root" env -i PATH=/usr/sbin:/usr/bin:/sbin:/bin HOME=/root LC_ALL=C.UTF-8 "$@"; }
installed() { in_root "$1" dpkg-query -W -f '${Package}\n' | sort; }
# install_debs ROOT PACKAGE...: the packages' .debs into ROOT with their Depends only; prints what
# came with them.
install_debs() {
  local root=$1 package
  shift
  local debs=()
  for package in "$@"; do
    cp "$(deb_of "$package")" "$root/tmp/debs/"
    debs+=("/tmp/debs/$(basename "$(deb_of "$package")")")
  done
  installed "$root" >"$root/tmp/before"
  in_root "$root" apt-get install -y -q --no-install-recommends "${debs[@]}" >"$root/tmp/apt.log" 2>&1 ||
    { cat "$root/tmp/apt.log" >&2; return 1; }
  installed "$root" | comm -13 "$root/tmp/before" - >"$root/tmp/pulled"
}
pulled_report() {  # pulled_report ROOT PACKAGE: how many packages and MB it pulled in
  local size=0
  if [ -s "$1/tmp/pulled" ]; then
    size=$(xargs chroot "$1" dpkg-query -W -f '${Installed-Size}\n' <"$1/tmp/pulled" | awk '{s += $1} END {printf "%.1f", s / 1024}')
  fi
  echo "$2 pulls in $(wc -l <"$1/tmp/pulled") packages, $size MB installed: $(tr '\n' ' ' <"$1/tmp/pulled")"
}
# in_fresh_root NAME PACKAGE...: root= a fresh root NAME with the PACKAGEs installed; says what
# they pulled in, or fails.
in_fresh_root() {
  fresh "$1"
  shift
  install_debs "$root" "$@" || { fail "apt-get install $* into a fresh Debian 12 root"; return 1; }
  pass "$(pulled_report "$root" "$*")"
}
graphics='^(libqt6|qt6-|libgl|libegl|libgbm|mesa|libdrm|libx11|libxcb)'

# posturelab-cli: headless.
if in_fresh_root cli posturelab-cli; then
  heavy=$(grep -E "$graphics" "$root/tmp/pulled" || true)
  [ -z "$heavy" ] && pass "posturelab-cli pulls in no Qt, OpenGL, Mesa or X library" ||
    fail "posturelab-cli pulls in $(echo $heavy)"
  in_root "$root" posturelab-cli run /usr/share/posturelab/scenes/paper.json --out /tmp/run >"$work/cli-run.txt" 2>&1 &&
    [ -s "$root/tmp/run/summary.json" ] && pass "posturelab-cli run paper.json in the fresh root" ||
    fail "posturelab-cli run paper.json: $(cat "$work/cli-run.txt")"
  status=0
  in_root "$root" posturelab-cli run /usr/share/posturelab/scenes/paper.json --out /tmp/plots --plots svg \
    >"$work/cli-plots.txt" 2>&1 || status=$?
  [ "$status" -eq 1 ] && grep -Fq "apt install posturelab)" "$work/cli-plots.txt" &&
    pass "--plots without the workbench's package names it: $(cat "$work/cli-plots.txt")" ||
    fail "--plots without the helper: exit $status, $(cat "$work/cli-plots.txt")"
fi

# posturelab: the workbench with the posturelab-cli of the same build.
if in_fresh_root workbench posturelab-cli posturelab; then
  in_root "$root" env QT_QPA_PLATFORM=offscreen posturelab --screenshot /tmp/shot.png >"$work/gui.txt" 2>&1 &&
    [ "$(od -An -tx1 -N8 "$root/tmp/shot.png" | tr -d ' ')" = 89504e470d0a1a0a ] &&
    pass "posturelab --screenshot in the fresh root" || fail "posturelab --screenshot: $(cat "$work/gui.txt")"
  in_root "$root" posturelab-cli run /usr/share/posturelab/scenes/paper.json --out /tmp/plots --plots svg \
    >"$work/helper.txt" 2>&1 && [ -s "$root/tmp/plots/torques-feedforward.svg" ] &&
    pass "posturelab-cli run --plots svg through the packaged helper" ||
    fail "posturelab-cli run --plots svg with posturelab installed: $(cat "$work/helper.txt")"
fi

# python3-posturelab.
if in_fresh_root python python3-posturelab; then
  in_root "$root" python3 -c "
import posturelab
run = posturelab.simulate(posturelab.load_scene('/tmp/paper.json'), 'feedforward')
assert posturelab.__version__ == '$version', posturelab.__version__
print(run.status, run.summary['max_posture_error'])" >"$work/python.txt" 2>&1 &&
    pass "python3 -c 'import posturelab' and a run: $(cat "$work/python.txt")" ||
    fail "python3 import posturelab in the fresh root: $(cat "$work/python.txt")"
fi

# posturelab-dev: an outside CMake project against the packaged engine.
if in_fresh_root dev posturelab-dev; then
  cp -r "$source/tests/consumer" "$root/tmp/consumer"
  if in_root "$root" apt-get install -y -q --no-install-recommends g++ cmake make >"$work/tools.txt" 2>&1; then
    in_root "$root" sh -c 'cmake -S /tmp/consumer -B /tmp/consumer-build -DCMAKE_BUILD_TYPE=Release &&
                           cmake --build /tmp/consumer-build && /tmp/consumer-build/posturelab_consumer /tmp/paper.json' \
      >"$work/consumer.txt" 2>&1 && pass "tests/consumer builds against posturelab-dev and runs" ||
      fail "tests/consumer against posturelab-dev: $(tail -30 "$work/consumer.txt")"
  else
    fail "apt-get install g++ cmake make (the consumer's tools): $(tail -5 "$work/tools.txt")"
  fi
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "every package installs into a fresh Debian 12 root and works there"
