#!/usr/bin/env bash
# Screenshots of the real ParaView GUI with the plugin: starts `paraview --script=Examples/ParaView/gui_tour.py` under
# Xvfb for each scene, waits, grabs the whole screen with ImageMagick's `import -window root`, and stops ParaView.
# Manual, not a CTest test (the pictures are looked at, then copied to Documentation/images/ when good).
#
#   Examples/ParaView/gui_screenshots.sh build/lib/paraview-5.11/plugins/LaplacianPyramid [out_dir] [wait_s]
#
# LPS_GUI_SCENES="signature" (or "segmentation") takes one screenshot only; wait_s (default 60) must cover ParaView's
# start and gui_tour.py's filters (the cup's best view renders about 50 ID-buffer images).
#
# Needs xvfb-run, imagemagick and xdotool (apt-get install imagemagick xdotool). ParaView runs with a throw-away
# HOME whose settings skip the welcome dialog; xdotool makes its window fill the screen (Xvfb has no window manager).
set -euo pipefail
plugin_dir=$(realpath "${1:?usage: $0 PLUGIN_DIR [OUT_DIR] [WAIT_S]}")
out=$(realpath -m "${2:-/tmp/lps-gui}")
wait_s=${3:-60}  # the cup's best view renders about 50 ID-buffer images first
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"

for scene in ${LPS_GUI_SCENES:-signature segmentation}; do
  home=$(mktemp -d)
  mkdir -p "$home/.config/ParaView"
  printf '[General]\nGeneralSettings.ShowWelcomeDialog=false\n' > "$home/.config/ParaView/ParaView5.11.0.ini"
  # shellcheck disable=SC2016  # the inner script gets its values as $0..$3, expanded by the inner bash
  PV_PLUGIN_PATH="$plugin_dir" LPS_SOURCE_DIR="$root" LPS_GUI_SCENE="$scene" HOME="$home" \
    xvfb-run -a -s "-screen 0 1600x1000x24" bash -c '
      paraview --script="$0/Examples/ParaView/gui_tour.py" > "$1/paraview_$2.log" 2>&1 &
      pv=$!
      xdotool search --sync --onlyvisible --name "ParaView" windowmove 0 0 windowsize 1600 1000 > /dev/null
      sleep "$3"
      import -window root "$1/paraview_gui_$2.png"
      kill "$pv"
      wait "$pv" || true' "$root" "$out" "$scene" "$wait_s"
  rm -rf "$home"
  echo "wrote $out/paraview_gui_$scene.png (log: $out/paraview_$scene.log)"
done
