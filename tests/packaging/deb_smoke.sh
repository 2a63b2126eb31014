#!/usr/bin/env bash
# Builds the .deb with CPack, checks it with Debian's lintian (no error, no warning), unpacks it
# into a temporary root and runs the installed program from there on an installed example: what
# a user who installs the package gets.
# Usage: deb_smoke.sh BUILD_DIR
set -euo pipefail
build=$1
root=$(mktemp -d)
trap 'rm -rf "$root"' EXIT
cd "$build"
cpack -G DEB -B "$root/out" > "$root/cpack.log" 2>&1 || { cat "$root/cpack.log"; exit 1; }
deb=$(ls "$root"/out/*.deb)
echo "package: $(basename "$deb")"
dpkg-deb --field "$deb" Package Version Depends
# The 3D view's QML modules are loaded at run time: dpkg-shlibdeps cannot see them.
depends=$(dpkg-deb --field "$deb" Depends)
for module in qml6-module-qtquick qml6-module-qtqml-workerscript qml6-module-quick3d; do
  grep -qw "$module" <<< "$depends" || { echo "the package does not depend on $module"; exit 1; }
done
# Debian's own checker: 0 errors and 0 warnings (infos and pedantic tags are allowed).
command -v lintian > /dev/null || { echo "lintian is not installed: run .ci/setup"; exit 1; }
lintian --fail-on error,warning "$deb" > "$root/lintian.log" 2>&1 \
  || { echo "lintian finds errors or warnings in $(basename "$deb"):"; cat "$root/lintian.log"; exit 1; }
grep -E '^(E|W): ' "$root/lintian.log" && { echo "lintian: errors or warnings above"; exit 1; }
echo "lintian: no errors, no warnings"
dpkg-deb -x "$deb" "$root/install"
for f in usr/bin/balance-studio usr/share/applications/io.github.gbalance.BalanceStudio.desktop \
         usr/share/metainfo/io.github.gbalance.BalanceStudio.metainfo.xml \
         usr/share/icons/hicolor/scalable/apps/balance-studio.svg \
         usr/share/icons/hicolor/48x48/apps/balance-studio.png \
         usr/share/balance-studio/examples/paper-table3.json \
         usr/share/balance-studio/scenes/surf.gltf usr/share/man/man1/balance-studio.1.gz \
         usr/share/doc/balance-studio/copyright usr/share/doc/balance-studio/changelog.gz; do
  [ -e "$root/install/$f" ] || { echo "missing in the package: $f"; exit 1; }
done
# Run from an unrelated folder so nothing is found relative to the source or build tree.
cd "$root"
QT_QPA_PLATFORM=offscreen "$root/install/usr/bin/balance-studio" --plan \
  "$root/install/usr/share/balance-studio/examples/paper-table3.json" --json > "$root/plan.json"
grep -q '"status": "ok"' "$root/plan.json" || { cat "$root/plan.json"; exit 1; }
# ... and exports a scene-linked example in every format, each passing the independent check.
share="$root/install/usr/share/balance-studio"
for out in surf.motion.json surf.csv surf.glb; do
  "$root/install/usr/bin/balance-studio" --export "$root/$out" --project "$share/examples/surf-waves.json" > /dev/null
  "$root/install/usr/bin/balance-studio" --verify "$root/$out" > /dev/null
done
echo "installed balance-studio planned the paper example and exported surf-waves (motion, csv, glb): ok"
