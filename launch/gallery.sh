#!/usr/bin/env bash
# Renders and audits every champion of docs/data/gallery/ and writes the
# gallery page, docs/GALLERY.md.
#
#   launch/gallery.sh [OUT_DIR]
#
# A champion is a scene from `springbok evolve --champion-scene`, committed as
# docs/data/gallery/NAME.toml beside NAME.txt (a short title, a line on what
# the champion is, then the commands that evolved it). For each, `springbok
# simulate` keeps a frame every 10 ms, `springbok render` turns them into
# OUT_DIR/NAME.gif (default docs/img/gallery/; 480 x 270 at 12 frames/s,
# springs coloured by stiffness) and `springbok audit` writes
# OUT_DIR/NAME.audit.csv; then run/gallery_page.py writes the page from
# the scenes and the audits. SPRINGBOK (default build/springbok) comes from
# the environment; rendering needs the viewer (viewer/install.sh).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
springbok=${SPRINGBOK:-$root/build/springbok}
champions="$root/docs/data/gallery"
out=${1:-$root/docs/img/gallery}
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for scene in "$champions"/*.toml; do
  name=$(basename "$scene" .toml)
  [ -f "$champions/$name.txt" ] || { echo "gallery: $champions/$name.txt is missing (title and command)" >&2; exit 2; }
  dt=$(sed -n 's/^dt = //p' "$scene" | head -n 1)
  every=$(awk -v dt="$dt" 'BEGIN { n = int(0.01 / dt + 0.5); print (n < 1 ? 1 : n) }')
  "$springbok" simulate "$scene" --out "$work/$name.h5" --every "$every" --no-xdmf >/dev/null
  "$springbok" render "$work/$name.h5" --out "$out/$name.gif" --size 480x270 --fps 12 --color material >/dev/null
  status=0   # 4: a check failed, which the page shows
  "$springbok" audit "$scene" --threads 1 --csv "$out/$name.audit.csv" >"$work/$name.audit" || status=$?
  [ "$status" -eq 0 ] || [ "$status" -eq 4 ] || { cat "$work/$name.audit" >&2; exit "$status"; }
  echo "gallery: $name: $(du -h "$out/$name.gif" | cut -f1) GIF; audit $(grep '^verdict' "$work/$name.audit")"
done
/usr/bin/python3 "$root/run/gallery_page.py" "$champions" "$out" --root "$root" >"$root/docs/GALLERY.md"
echo "gallery: wrote $root/docs/GALLERY.md"
