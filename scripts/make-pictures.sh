#!/usr/bin/env bash
# The README's pictures, made by lps's own offscreen rendering from the bundled meshes: make pictures writes them
# into Documentation/images; the test docs.readme_pictures runs this script into a scratch folder.
# usage: scripts/make-pictures.sh LPS_BINARY OUTPUT_DIR   (needs an X display: run under xvfb-run -a)
set -euo pipefail
lps=$1
out=$2
data="$(cd "$(dirname "$0")/.." && pwd)/Testing/Data"
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The paper's 3DLPS, whose levels the README's captions name (the command line's default is the robust signature).
"$lps" signature "$data/bunny_npm.off" --paper -o "$work/bunny_lps.vtp" --quiet
"$lps" render "$work/bunny_lps.vtp" --level 1 -o "$out/bunny_lps_level1.png" --quiet
"$lps" render "$work/bunny_lps.vtp" --level 20 -o "$out/bunny_lps_level20.png" --quiet
"$lps" segment "$data/bunny_npm.off" --paper -n 6 -o "$work/bunny_segments.vtp" --png "$out/bunny_segments.png" --quiet \
  > /dev/null
"$lps" bestview "$work/bunny_lps.vtp" --function level --level 1 -o "$out/bunny_bestview_level1.png" --quiet \
  > /dev/null
echo "pictures: wrote bunny_lps_level1.png, bunny_lps_level20.png, bunny_segments.png and bunny_bestview_level1.png" \
  "into $out"
