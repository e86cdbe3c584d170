#!/usr/bin/env bash
# `cmake --install` of this build into a fresh prefix, then what a user does with that tree: run lps, import lps,
# load the plugin through its .plugins.xml, and build Downstream/ (find_package(LaplacianPyramid)) and run it.
#   test_install.sh CMAKE BUILD_DIR WORK_DIR PYTHON [PVPYTHON]
set -euo pipefail
CMAKE="$1" BUILD="$2" WORK="$3" PYTHON="$4" PVPYTHON="${5:-}"
HERE="$(cd "$(dirname "$0")" && pwd)"
P="$WORK/prefix"
# Nothing from the build tree may leak in: the installed files must find each other on their own.
unset LD_LIBRARY_PATH PYTHONPATH PV_PLUGIN_PATH PV_PLUGIN_CONFIG_FILE

rm -rf "$WORK" && mkdir -p "$WORK"
"$CMAKE" --install "$BUILD" --prefix "$P" > "$WORK/install.log"
echo "installed $(find "$P" -type f | wc -l) files into $P"

config="$(find "$P" -name LaplacianPyramidConfig.cmake)"
libdir="$(dirname "$(dirname "$(dirname "$config")")")"
for f in bin/lps include/LaplacianPyramid/vtkLaplacianPyramidSignature.h include/LaplacianPyramid/Core/Types.h \
    lib/python3/dist-packages/lps/__init__.py; do
  test -e "$P/$f" || { echo "missing: $P/$f"; exit 1; }
done
ls "$libdir"/libvtkLaplacianPyramidFilters.so* "$libdir"/libvtkLaplacianPyramidBestView.so* \
  "$libdir"/libLaplacianPyramidCore.a > /dev/null

"$P/bin/lps" --version
"$PYTHON" - "$P/lib/python3/dist-packages" <<'EOF'
import sys
sys.path.insert(0, sys.argv[1])
import lps
assert lps.__file__.startswith(sys.argv[1]), lps.__file__
print("import lps:", lps.__file__, "levels", lps.vtkLaplacianPyramidSignature().GetNumberOfLevels())
EOF

if [ -n "$PVPYTHON" ]; then
  xml="$(ls "$libdir"/paraview-*/plugins/LaplacianPyramid.plugins.xml)"
  test -f "$(dirname "$xml")/LaplacianPyramid/LaplacianPyramid.so"
  grep -q 'name="LaplacianPyramid" auto_load="1"' "$xml"
  PV_PLUGIN_CONFIG_FILE="$xml" "$PVPYTHON" -c \
    "import paraview.simple as s; print('plugin auto-loaded:', hasattr(s, 'LaplacianPyramidSignature'))" \
    2>&1 | tee "$WORK/pvpython.log" | grep -q "plugin auto-loaded: True" || { cat "$WORK/pvpython.log"; exit 1; }
  echo "plugin auto-loaded from $xml"
fi

"$CMAKE" -S "$HERE/Downstream" -B "$WORK/downstream" -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$P" \
  > "$WORK/downstream-configure.log" 2>&1 || { tail -30 "$WORK/downstream-configure.log"; exit 1; }
"$CMAKE" --build "$WORK/downstream" > "$WORK/downstream-build.log" 2>&1 || { tail -30 "$WORK/downstream-build.log"; exit 1; }
"$WORK/downstream/lps-downstream"
echo "install test ok"
