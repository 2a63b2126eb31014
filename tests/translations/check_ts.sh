#!/usr/bin/env bash
# lupdate over the sources must leave no string unfinished and none obsolete in the committed
# translations: a new or changed tr() string without its translation fails here.
# Usage: check_ts.sh LUPDATE LRELEASE SOURCE_DIR
set -euo pipefail
lupdate=$1 lrelease=$2 src=$3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for ts in "$src"/translations/*.ts; do
  copy="$tmp/$(basename "$ts")"
  cp "$ts" "$copy"
  # The same scan as the update_translations target, but without -no-obsolete, so strings that
  # left the sources show up as vanished instead of being dropped silently.
  (cd "$src" && "$lupdate" -silent -locations none app model widgets -ts "$copy")
  unfinished=$(grep -c 'type="unfinished"' "$copy" || true)
  obsolete=$(grep -cE 'type="(vanished|obsolete)"' "$copy" || true)
  echo "$(basename "$ts"): $unfinished unfinished, $obsolete obsolete after lupdate"
  if [ "$unfinished" != 0 ] || [ "$obsolete" != 0 ]; then
    grep -B3 -E 'type="(unfinished|vanished|obsolete)"' "$copy" | grep '<source>' | head -n 20
    status=1
  fi
  "$lrelease" -silent "$ts" -qm "$tmp/check.qm" || status=1
done
exit $status
