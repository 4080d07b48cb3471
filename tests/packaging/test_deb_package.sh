#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the Debian packages from a complete build tree (cmake/Packaging.cmake: posturelab-cli,
# posturelab, python3-posturelab, posturelab-dev), unpacks them and checks what they hold:
#   test_deb_package.sh BUILD_DIR SOURCE_DIR VERSION [fortified|plain]
# Files (binaries, scenes, desktop entry, metainfo, icons) each in its package, the control
# fields (Depends from dpkg-shlibdeps and between the packages, Suggests), desktop-file-validate, appstreamcli validate, the packaged
# posturelab-cli on the packaged scenes, the packaged GUI's --screenshot with the scenes
# of the package, and what Debian asks (section 7: copyright, changelog, man pages that troff
# reads without a warning, completion, hardening, the scene MIME type, lintian on each package).
# test_deb_install.sh installs them into fresh Debian 12 roots. Every failed check is printed; exit 1
# if any failed.
set -euo pipefail
build=$1 source=$2 version=$3 compiled=${4:-plain}
app_id=io.github.posturelab.PostureLab
icon_sizes=(16 22 24 32 48 64 128 256)

failures=0
fail() { echo "FAIL: $*" >&2; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }
need() { command -v "$1" >/dev/null || { echo "FAIL: $1 not found (run packaging/install-deps.sh)" >&2; exit 1; }; }
for tool in cpack dpkg-deb dpkg-shlibdeps desktop-file-validate appstreamcli readelf; do need "$tool"; done

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# 1. The packages, from what the build tree holds: exactly these four.
packages=(posturelab-cli posturelab python3-posturelab posturelab-dev)
(cd "$build" && cpack -G DEB -B "$work/out" >"$work/cpack.log" 2>&1) ||
  { cat "$work/cpack.log" >&2; echo "FAIL: cpack -G DEB" >&2; exit 1; }
arch=$(dpkg --print-architecture)
declare -A deb
for package in "${packages[@]}"; do
  deb[$package]=$work/out/${package}_${version}_${arch}.deb
  [ -f "${deb[$package]}" ] || { echo "FAIL: cpack wrote no ${package}_${version}_${arch}.deb" >&2; exit 1; }
done
mapfile -t debs < <(find "$work/out" -maxdepth 1 -name '*.deb' -printf '%f\n' | sort)
[ ${#debs[@]} -eq ${#packages[@]} ] && pass "cpack wrote ${debs[*]}" ||
  fail "cpack wrote ${#debs[@]} packages, expected ${#packages[@]}: ${debs[*]}"

# 2. Control fields: Depends from dpkg-shlibdeps and between the packages of one version.
field() { dpkg-deb -f "${deb[$1]}" "$2"; }  # field PACKAGE FIELD
names() {  # names PACKAGE FIELD NAME...: FIELD of PACKAGE names every NAME
  local package=$1 name=$2 value
  value=$(field "$package" "$name")
  shift 2
  for item in "$@"; do
    grep -Fq -e ", $item " -e ", $item," <<<", $value," && pass "$package $name names $item" ||
      fail "$package $name lacks $item: $value"
  done
}
for package in "${packages[@]}"; do
  [ "$(field "$package" Package)" = "$package" ] && [ "$(field "$package" Version)" = "$version" ] &&
    [ "$(field "$package" Source)" = posturelab ] && pass "$package $version from the source posturelab" ||
    fail "$package: Package $(field "$package" Package), Version $(field "$package" Version), Source $(field "$package" Source)"
done
names posturelab-cli Depends libc6 libstdc++6 libbox2d2
heavy=$(field posturelab-cli Depends | tr ',' '\n' | grep -E 'qt6|qcustomplot|ompl|libav|libsw|libgl|libegl|libx11' || true)
[ -z "$heavy" ] && pass "posturelab-cli Depends names no Qt, QCustomPlot, OMPL, FFmpeg or OpenGL library" ||
  fail "posturelab-cli Depends names $(echo $heavy)"
names posturelab-cli Suggests parallel slurm-wlm posturelab
names posturelab Depends "posturelab-cli (= $version)" libqt6widgets6 libqcustomplot2.1-qt6 libompl16 libavcodec59 libavformat59 libswscale6
names python3-posturelab Depends python3 python3-numpy
names posturelab-dev Depends libeigen3-dev nlohmann-json3-dev libbox2d-dev libompl-dev

# 3. The file lists: everything under /usr, nothing from the build tree; each file in the
# package it belongs to. All four are unpacked into one tree, as installed together.
root=$work/root
: >"$work/contents"
for package in "${packages[@]}"; do
  dpkg-deb -c "${deb[$package]}" | awk '{print $6}' | sed 's|^\./|/|' >"$work/contents.$package"
  cat "$work/contents.$package" >>"$work/contents"
  outside=$(grep -Ev '^/$|^/usr(/|$)' "$work/contents.$package" || true)
  [ -z "$outside" ] && pass "every file of $package is under /usr" || fail "files of $package outside /usr: $outside"
  dpkg-deb -x "${deb[$package]}" "$root"
done
doubled=$(grep -v '/$' "$work/contents" | sort | uniq -d)
[ -z "$doubled" ] && pass "no file is in two packages" || fail "files in two packages: $doubled"
expect_file() { [ -f "$root$1" ] && pass "$1" || fail "missing $1"; }
in_package() {  # in_package PACKAGE PATH...: each PATH is a file of PACKAGE
  local package=$1 path
  shift
  for path in "$@"; do
    grep -qx -- "$path" "$work/contents.$package" && pass "$path is in $package" || fail "$path is not in $package"
  done
}
in_package posturelab-cli /usr/bin/posturelab-cli /usr/share/man/man1/posturelab-cli.1.gz \
  /usr/share/bash-completion/completions/posturelab-cli /usr/share/posturelab/scenes/paper.json
in_package posturelab /usr/bin/posturelab /usr/libexec/posturelab/posturelab-cli-full \
  /usr/share/man/man1/posturelab.1.gz /usr/share/applications/$app_id.desktop
in_package python3-posturelab /usr/lib/python3/dist-packages/posturelab/__init__.py
in_package posturelab-dev /usr/include/posturelab/sim/simulation.hpp /usr/lib/cmake/PostureLab/PostureLabConfig.cmake
for binary in posturelab posturelab-cli; do
  expect_file "/usr/bin/$binary"
  [ -x "$root/usr/bin/$binary" ] || fail "/usr/bin/$binary is not executable"
  if readelf -d "$root/usr/bin/$binary" | grep -Eq 'R(UN)?PATH'; then
    fail "/usr/bin/$binary carries an RPATH/RUNPATH: $(readelf -d "$root/usr/bin/$binary" | grep -E 'R(UN)?PATH')"
  fi
done
scenes=/usr/share/posturelab/scenes
expect_file "$scenes/paper.json"
for scene in "$source"/scenes/*.json; do
  [ -e "$scene" ] || continue
  cmp -s "$scene" "$root$scenes/$(basename "$scene")" && pass "$scenes/$(basename "$scene")" ||
    fail "$scenes/$(basename "$scene") is missing or differs from the source tree"
done
desktop=/usr/share/applications/$app_id.desktop
metainfo=/usr/share/metainfo/$app_id.metainfo.xml
expect_file "$desktop"
expect_file "$metainfo"
expect_file "/usr/share/icons/hicolor/scalable/apps/$app_id.svg"
for size in "${icon_sizes[@]}"; do
  png=/usr/share/icons/hicolor/${size}x${size}/apps/$app_id.png
  expect_file "$png"
  [ -f "$root$png" ] || continue
  # PNG: 8-byte signature, IHDR length and type, then width and height as 32-bit big-endian.
  read -r w3 w2 w1 w0 h3 h2 h1 h0 < <(od -An -tu1 -j16 -N8 "$root$png")
  width=$(((w3 << 24) | (w2 << 16) | (w1 << 8) | w0)) height=$(((h3 << 24) | (h2 << 16) | (h1 << 8) | h0))
  [ "$width" = "$size" ] && [ "$height" = "$size" ] || fail "$png is ${width}x${height}, expected ${size}x${size}"
done

# 4. The desktop entry and the metainfo validate and agree with each other and the package.
desktop-file-validate "$root$desktop" && pass "desktop-file-validate" || fail "desktop-file-validate $desktop"
appstreamcli validate --no-net "$root$metainfo" >"$work/appstream.log" 2>&1 && pass "appstreamcli validate" ||
  { cat "$work/appstream.log" >&2; fail "appstreamcli validate $metainfo"; }
grep -qx "Icon=$app_id" "$root$desktop" && pass "desktop Icon=$app_id" || fail "desktop Icon is not $app_id"
exec_binary=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$root$desktop")
[ -x "$root/usr/bin/$exec_binary" ] && pass "desktop Exec=$exec_binary is packaged" ||
  fail "desktop Exec=$exec_binary is not in /usr/bin"
grep -q "<launchable type=\"desktop-id\">$app_id.desktop</launchable>" "$root$metainfo" &&
  pass "metainfo launchable is $app_id.desktop" || fail "metainfo launchable does not name $app_id.desktop"
grep -q "<release version=\"$version\"" "$root$metainfo" && pass "metainfo has release $version" ||
  fail "metainfo has no <release version=\"$version\"> (update it with the project version)"

# 5. The packaged programs run from the unpacked tree.
cli=$root/usr/bin/posturelab-cli
"$cli" --help >"$work/help.txt" && pass "posturelab-cli --help" || fail "posturelab-cli --help exited non-zero"
for scene in "$root$scenes"/*.json; do
  [ -e "$scene" ] || continue
  "$cli" validate "$scene" >"$work/validate.txt" 2>&1 && pass "validate $(basename "$scene"): $(head -1 "$work/validate.txt")" ||
    fail "posturelab-cli validate $scene: $(cat "$work/validate.txt")"
done
if grep -Eq '^  run( |$)' "$work/help.txt"; then
  if "$cli" run "$root$scenes/paper.json" --out "$work/run" >"$work/run.txt" 2>&1; then
    pass "posturelab-cli run paper.json"
    [ -s "$work/run/summary.json" ] || fail "run wrote no summary.json"
    compgen -G "$work/run/trace-*.csv" >/dev/null || fail "run wrote no trace-*.csv"
  else
    fail "posturelab-cli run paper.json: $(cat "$work/run.txt")"
  fi
else
  echo "note: posturelab-cli has no run command yet; only validate was checked"
fi
"$root/usr/bin/posturelab" --version >"$work/gui-version.txt" 2>&1 &&
  grep -q "$version" "$work/gui-version.txt" && pass "posturelab --version: $(cat "$work/gui-version.txt")" ||
  fail "posturelab --version: $(cat "$work/gui-version.txt")"

# The Python package: in Debian's dist-packages (the compiled engine, the Python beside it, its
# PEP 561 stubs and py.typed), importable by Debian's python3 from the package, its numbers
# those of the packaged command line; Depends names the interpreter and NumPy.
module=$(grep -E '^/usr/lib/python3/dist-packages/posturelab/_posturelab\.cpython-[0-9]+-[^/]*\.so$' "$work/contents" || true)
if [ -n "$module" ]; then
  pass "$module"
  for file in __init__.py __init__.pyi py.typed; do
    grep -qx "/usr/lib/python3/dist-packages/posturelab/$file" "$work/contents" && pass "posturelab/$file" ||
      fail "the package lacks /usr/lib/python3/dist-packages/posturelab/$file"
  done
  if PYTHONPATH="$root/usr/lib/python3/dist-packages" /usr/bin/python3 -c "
import json, sys, posturelab
run = posturelab.simulate(posturelab.load_scene(sys.argv[1]), 'feedforward')
cli = json.load(open(sys.argv[2]))['runs']
assert posturelab.__version__ == sys.argv[3], posturelab.__version__
assert posturelab.__file__.startswith(sys.argv[4]), posturelab.__file__
assert run.summary['max_posture_error'] == cli[0]['max_posture_error'], (run.summary, cli[0])
print(run.status, run.summary['max_posture_error'])
" "$root$scenes/paper.json" "$work/run/summary.json" "$version" "$root" >"$work/python.txt" 2>&1; then
    pass "import posturelab from the package: $(cat "$work/python.txt")"
  else
    fail "import posturelab from the package: $(cat "$work/python.txt")"
  fi
else
  fail "the Python module is not in /usr/lib/python3/dist-packages"
fi

# 6. The packaged GUI starts without the source tree: it finds its default scene in
# ../share/posturelab/scenes beside the binary, or in $POSTURELAB_SCENES_DIR (which comes first).
# The binary still knows the source tree's scenes/ as a later fallback, so the package's own
# paper.json is replaced by a broken one in a relocated copy: the start must then fail on it.
gui=$root/usr/bin/posturelab
png_ok() { [ -s "$1" ] && [ "$(od -An -tx1 -N8 "$1" | tr -d ' ')" = 89504e470d0a1a0a ]; }
screenshot() {  # screenshot BINARY OUT.png [VAR=VALUE...]: the GUI's --screenshot, headless
  local binary=$1 out=$2
  shift 2
  env -u POSTURELAB_SCENES_DIR QT_QPA_PLATFORM=offscreen "$@" "$binary" --screenshot "$out" >"$work/gui.txt" 2>&1
}
if screenshot "$gui" "$work/installed.png" && png_ok "$work/installed.png"; then
  pass "posturelab --screenshot from the unpacked package"
else
  fail "posturelab --screenshot from the unpacked package: $(cat "$work/gui.txt")"
fi
if screenshot "$gui" "$work/variable.png" POSTURELAB_SCENES_DIR="$root$scenes" && png_ok "$work/variable.png"; then
  pass "posturelab --screenshot with POSTURELAB_SCENES_DIR in the package"
else
  fail "posturelab --screenshot with POSTURELAB_SCENES_DIR=$root$scenes: $(cat "$work/gui.txt")"
fi
mkdir -p "$work/broken"
echo '{ "format": "posturelab-scene"' >"$work/broken/paper.json"
status=0
screenshot "$gui" "$work/broken.png" POSTURELAB_SCENES_DIR="$work/broken" || status=$?
[ "$status" -eq 2 ] && grep -Fq "$work/broken/paper.json" "$work/gui.txt" &&
  pass "POSTURELAB_SCENES_DIR comes first (its broken paper.json is reported)" ||
  fail "POSTURELAB_SCENES_DIR=$work/broken: exit $status, $(cat "$work/gui.txt")"
cp -a "$root/usr" "$work/relocated"
echo '{ "format": "posturelab-scene"' >"$work/relocated/share/posturelab/scenes/paper.json"
status=0
screenshot "$work/relocated/bin/posturelab" "$work/relocated.png" || status=$?
[ "$status" -eq 2 ] && grep -Fq "$work/relocated/share/posturelab/scenes/paper.json" "$work/gui.txt" &&
  pass "the GUI reads its default scene from ../share/posturelab/scenes beside it" ||
  fail "relocated package with a broken paper.json: exit $status, $(cat "$work/gui.txt")"

# 7. What Debian asks of a package (lintian's checks and more): copyright and changelog, a
# Maintainer with an e-mail, a description whose synopsis is not repeated and whose lines fit,
# hardened binaries, man pages and shell completion for both programs, the scene MIME type
# registered and named by the desktop entry and the metainfo, and lintian itself when present.
for package in "${packages[@]}"; do
  doc=/usr/share/doc/$package
  in_package "$package" "$doc/copyright" "$doc/changelog.gz"
  grep -q '^Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/' "$root$doc/copyright" &&
    grep -q '^License: GPL-3+' "$root$doc/copyright" && pass "$doc/copyright is DEP-5, GPL-3+" ||
    fail "$doc/copyright is not a DEP-5 file naming GPL-3+"
  changelog_head=$(gzip -dc "$root$doc/changelog.gz" 2>/dev/null | head -1 || true)
  [[ $changelog_head == "posturelab ($version) "* ]] && pass "$doc/changelog.gz starts with $version" ||
    fail "$doc/changelog.gz first line '$changelog_head', expected posturelab ($version) …"
  maintainer=$(field "$package" Maintainer)
  [[ $maintainer =~ ^[^\<]+\ \<[^@\>]+@[^\>]+\>$ ]] && pass "$package Maintainer: $maintainer" ||
    fail "$package Maintainer without an e-mail: $maintainer"
done
doc=/usr/share/doc/posturelab
# The engine's API documentation (Doxygen, cmake/ApiDocs.cmake) with its main page, beside its headers.
api=/usr/share/doc/posturelab-dev/api/index.html
in_package posturelab-dev "$api"
grep -q "scene → run → trace" "$root$api" 2>/dev/null && pass "$api is the API main page" ||
  fail "$api lacks the API main page's data flow"
# A homepage only where the project has one (-DPOSTURELAB_HOMEPAGE, none by default): the
# Homepage field, the copyright's Source and the metainfo's homepage name the same URL or are
# all absent; no file of the package's metadata keeps an unsubstituted @VARIABLE@.
homepage=$(field posturelab Homepage)
copyright_source=$(sed -n 's/^Source: //p' "$root$doc/copyright")
metainfo_homepage=$(sed -n 's|.*<url type="homepage">\(.*\)</url>.*|\1|p' "$root$metainfo")
[ "$copyright_source" = "$homepage" ] && [ "$metainfo_homepage" = "$homepage" ] &&
  pass "homepage '${homepage}' in control, copyright Source and metainfo alike" ||
  fail "homepage differs: control '$homepage', copyright Source '$copyright_source', metainfo '$metainfo_homepage'"
[ -z "$homepage" ] || [[ $homepage =~ ^https?:// ]] || fail "Homepage is not an http(s) URL: $homepage"
unsubstituted=$(grep -l '@[A-Z_]*@' "$root$doc/copyright" "$root$metainfo" 2>/dev/null || true)
[ -z "$unsubstituted" ] && pass "no @VARIABLE@ left in copyright and metainfo" || fail "unsubstituted variables in $unsubstituted"
synopses=()
for package in "${packages[@]}"; do
  mapfile -t description < <(field "$package" Description)
  synopses+=("${description[0]}")
  [ "${#description[@]}" -ge 3 ] && [ "${description[1]# }" != "${description[0]}" ] &&
    pass "$package Description synopsis not repeated" || fail "$package Description synopsis repeated or no extended text"
  long=$(printf '%s\n' "${description[@]}" | awk 'length($0) > 80' | head -1)
  [ -z "$long" ] && pass "$package Description lines ≤ 80" || fail "$package Description line over 80: $long"
done
[ "$(printf '%s\n' "${synopses[@]}" | sort -u | wc -l)" -eq ${#packages[@]} ] && pass "every package has its own synopsis" ||
  fail "packages share a synopsis: $(printf '%s; ' "${synopses[@]}")"
for binary in usr/bin/posturelab usr/bin/posturelab-cli; do
  readelf -d "$root/$binary" | grep -E 'BIND_NOW|FLAGS.*NOW' >/dev/null && readelf -lW "$root/$binary" | grep GNU_RELRO >/dev/null &&
    pass "$binary: full RELRO" || fail "$binary: not linked with -z relro -z now"
  if [ "$compiled" = fortified ]; then
    readelf --dyn-syms -W "$root/$binary" | grep '__[a-z_]*_chk' >/dev/null && pass "$binary: fortified calls" ||
      fail "$binary: no _chk functions (not built with _FORTIFY_SOURCE)"
  fi
done
for program in posturelab posturelab-cli; do
  page=/usr/share/man/man1/$program.1.gz
  expect_file "$page"
  [ -f "$root$page" ] || continue
  gzip -dc "$root$page" | grep -i "^\.TH \"\?$program" >/dev/null && pass "$page is a man page" || fail "$page has no .TH $program"
  # ASCII only (packaging/man-ascii.sh writes \[uXXXX]), so that troff reads it in the C locale.
  gzip -dc "$root$page" | LC_ALL=C grep -n '[^[:print:][:space:]]' | head -3 >"$work/man-8bit.txt" || true
  [ ! -s "$work/man-8bit.txt" ] && pass "$page is ASCII" || fail "$page holds non-ASCII bytes: $(cat "$work/man-8bit.txt")"
  if command -v groff >/dev/null; then
    gzip -dc "$root$page" | LC_ALL=C groff -ww -man -Tutf8 >/dev/null 2>"$work/troff.txt" || true
    [ ! -s "$work/troff.txt" ] && pass "groff -ww -man reads $page without a warning under LC_ALL=C" ||
      fail "groff -ww -man warns on $page: $(head -5 "$work/troff.txt")"
  fi
  expect_file "/usr/share/bash-completion/completions/$program"
  expect_file "/usr/share/zsh/vendor-completions/_$program"
  bash -n "$root/usr/share/bash-completion/completions/$program" && pass "bash completion of $program parses" ||
    fail "bash completion of $program does not parse"
done
# Every command of the packaged posturelab-cli is in its man page, and bash completes it.
mapfile -t commands < <(sed -n '/^Commands:/,/^$/s/^  \([a-z][a-z-]*\) .*/\1/p' "$work/help.txt")
[ "${#commands[@]}" -ge 5 ] || fail "no commands found in posturelab-cli --help"
cli_page=$(gzip -dc "$root/usr/share/man/man1/posturelab-cli.1.gz" 2>/dev/null || true)
completion_of() {  # completion_of SCRIPT WORD...: what bash offers for the last WORD
  bash -c 'source "$1"; shift; COMP_WORDS=("$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1));
           _posturelab_cli; printf "%s\n" "${COMPREPLY[@]}"' _ "$@"
}
bash_cli=$root/usr/share/bash-completion/completions/posturelab-cli
for command in "${commands[@]}"; do
  grep -q -- "$command" <<<"$cli_page" || fail "man posturelab-cli does not mention $command"
  completion_of "$bash_cli" posturelab-cli "${command:0:2}" | grep -x -- "$command" >/dev/null ||
    fail "bash does not complete '${command:0:2}' to $command"
done
completion_of "$bash_cli" posturelab-cli run --contr | grep -x -- --controller >/dev/null &&
  pass "bash completes run --contr to --controller" || fail "bash does not complete run --contr"
mime=/usr/share/mime/packages/$app_id.xml
expect_file "$mime"
grep -qx 'MimeType=application/x-posturelab-scene;' "$root$desktop" && pass "desktop MimeType names the scene type" ||
  fail "desktop entry has no MimeType=application/x-posturelab-scene;"
grep -q '<mediatype>application/x-posturelab-scene</mediatype>' "$root$metainfo" &&
  grep -q '<project_license>GPL-3.0-or-later</project_license>' "$root$metainfo" &&
  grep -q '<metadata_license>CC0-1.0</metadata_license>' "$root$metainfo" &&
  pass "metainfo: licenses, media type" || fail "metainfo lacks a license or the media type"
if command -v update-mime-database >/dev/null && command -v gio >/dev/null && [ -f /usr/share/mime/packages/freedesktop.org.xml ]; then
  mkdir -p "$work/mime/mime/packages"
  cp /usr/share/mime/packages/freedesktop.org.xml "$root$mime" "$work/mime/mime/packages/"
  update-mime-database "$work/mime/mime" >/dev/null 2>&1
  type_of() { XDG_DATA_DIRS="$work/mime" XDG_DATA_HOME="$work/none" gio info -a standard::content-type "$1" | sed -n 's/.*content-type: //p'; }
  echo '{"format": "something-else", "version": 1}' >"$work/other.json"
  [ "$(type_of "$root$scenes/paper.json")" = application/x-posturelab-scene ] && [ "$(type_of "$work/other.json")" = application/json ] &&
    pass "paper.json is application/x-posturelab-scene by content, other JSON stays application/json" ||
    fail "MIME type of paper.json: $(type_of "$root$scenes/paper.json"), of other JSON: $(type_of "$work/other.json")"
else
  echo "note: update-mime-database or gio missing; the scene type was not looked up"
fi
if command -v lintian >/dev/null; then
  # -I: informational tags too, printed; only errors and warnings fail, and any hardening-*
  # tag (lintian reports a missing _FORTIFY_SOURCE only as information) in a fortified build.
  # Its exit status: 0 ran, nothing at --fail-on (errors); 2 ran and found errors (listed
  # below); 1 or anything else: lintian itself failed, and its silence is no "clean".
  lintian_status=0
  lintian --tag-display-limit 0 -I "${deb[@]}" >"$work/lintian.txt" 2>&1 || lintian_status=$?
  { grep -E '^[EWI]: ' "$work/lintian.txt" || true; } | sed 's/^/  lintian: /'
  if [ "$lintian_status" -ne 0 ] && [ "$lintian_status" -ne 2 ]; then
    fail "lintian did not run to its end (exit $lintian_status):"
    sed 's/^/  /' "$work/lintian.txt" >&2
  elif [ "$lintian_status" -eq 2 ] && ! grep -Eq '^E: ' "$work/lintian.txt"; then
    fail "lintian exited 2 (errors found) but printed no error tag:"
    sed 's/^/  /' "$work/lintian.txt" >&2
  elif grep -Eq '^[EW]: ' "$work/lintian.txt"; then
    fail "lintian: $(grep -Ec '^E: ' "$work/lintian.txt") error(s), $(grep -Ec '^W: ' "$work/lintian.txt") warning(s):"
    grep -E '^[EW]: ' "$work/lintian.txt" >&2
  else
    pass "lintian: no errors, no warnings"
  fi
  if [ "$compiled" = fortified ]; then
    if grep -Eq '^[EWI]: [^ ]+ hardening-' "$work/lintian.txt"; then
      fail "lintian hardening tags in a fortified build:"
      grep -E '^[EWI]: [^ ]+ hardening-' "$work/lintian.txt" >&2
    else
      pass "lintian: no hardening tag"
    fi
  fi
else
  echo "note: lintian not installed; the package was not linted (packaging/install-deps.sh installs it)"
fi

echo "package contents:"
grep -v '/$' "$work/contents" | sed 's/^/  /'
if [ "$failures" -ne 0 ]; then
  echo "$failures check(s) failed" >&2
  exit 1
fi
echo "all package checks passed"
