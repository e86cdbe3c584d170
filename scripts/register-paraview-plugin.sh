#!/bin/bash
# Lists the plugin in ParaView's plugin configuration, so that paraview, pvpython and pvbatch know it by name:
# *Tools ▸ Manage Plugins* shows it, and LoadDistributedPlugin('LaplacianPyramid') loads it, without
# PV_PLUGIN_PATH.
#
#   scripts/register-paraview-plugin.sh PATH/TO/LaplacianPyramid.so
#
# ParaView 5.11 reads `paraview.conf` beside its executable at start: one plugin-list XML file per line. Debian 12
# ships the list of its own plugins (paraview.plugins.xml) but no paraview.conf, so by name it knows none. This
# writes a list for this plugin beside it (LaplacianPyramid.catalog.xml, auto_load 0: known, loaded on request, so
# loading it by name never loads it twice), and puts that list, and Debian's own if the file is new, in
# paraview.conf; a line for an earlier checkout of this plugin is replaced. Without write access it uses sudo where
# that needs no password (as the set-up does for its packages), else it says what to run and changes nothing.
set -euo pipefail

plugin=$(readlink -f "${1:?usage: $0 PATH/TO/LaplacianPyramid.so}")
[ -f "$plugin" ] || { echo "register-paraview-plugin: no plugin at $plugin" >&2; exit 1; }
executable=$(command -v paraview || command -v pvpython || true)
if [ -z "$executable" ]; then
  echo "register-paraview-plugin: ParaView is not installed; nothing to register" >&2
  exit 0
fi
bindir=$(dirname "$(readlink -f "$executable")")
conf="$bindir/paraview.conf"
catalog="$(dirname "$plugin")/LaplacianPyramid.catalog.xml"
content="<?xml version=\"1.0\"?>
<Plugins>
  <Plugin name=\"LaplacianPyramid\" filename=\"$plugin\" auto_load=\"0\"/>
</Plugins>"
[ -f "$catalog" ] && [ "$(cat "$catalog")" = "$content" ] || printf '%s\n' "$content" > "$catalog"

if [ -f "$conf" ] && grep -qxF "$catalog" "$conf"; then
  exit 0 # registered already
fi
lines=()
if [ -f "$conf" ]; then
  while IFS= read -r line; do
    # An earlier checkout's list of this plugin gives way to this one.
    [[ "$line" == */LaplacianPyramid.catalog.xml ]] || lines+=("$line")
  done < "$conf"
else
  for own in /usr/lib/*/paraview-*/plugins/paraview.plugins.xml /usr/lib/paraview-*/plugins/paraview.plugins.xml; do
    [ -f "$own" ] && lines+=("$own")
  done
fi
lines+=("$catalog")
new=$(mktemp)
printf '%s\n' "${lines[@]}" > "$new"
chmod 644 "$new"
if { [ -f "$conf" ] && [ -w "$conf" ]; } || { [ ! -e "$conf" ] && [ -w "$bindir" ]; }; then
  mv "$new" "$conf"
elif [ "$(id -u)" -ne 0 ] && sudo -n true 2> /dev/null; then
  sudo -n cp "$new" "$conf" && rm -f "$new" # as the set-up installs its packages
else
  rm -f "$new"
  echo "register-paraview-plugin: cannot write $conf; to load the plugin by name, run as root:" >&2
  echo "  bash $(readlink -f "$0") $plugin" >&2
  exit 0
fi
echo "register-paraview-plugin: ParaView now lists the plugin ($conf)"
