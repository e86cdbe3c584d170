#!/usr/bin/env bash
# The Debian package of this build: cpack -G DEB, its control fields, then `dpkg -x` into a scratch root (no
# dpkg database touched) and the tool and the Python package run from there.
#   test_deb.sh CPACK BUILD_DIR WORK_DIR PYTHON
set -euo pipefail
CPACK="$1" BUILD="$2" WORK="$3" PYTHON="$4"
unset LD_LIBRARY_PATH PYTHONPATH

rm -rf "$WORK" && mkdir -p "$WORK"
(cd "$BUILD" && "$CPACK" -G DEB -B "$WORK/out" > "$WORK/cpack.log" 2>&1) || { tail -30 "$WORK/cpack.log"; exit 1; }
deb="$(ls "$WORK"/out/*.deb)"
dpkg-deb -I "$deb" | tee "$WORK/control.txt"
depends="$(dpkg-deb -f "$deb" Depends)"
# ParaView's VTK through dpkg-shlibdeps (or Debian's VTK in a plain-VTK build), and the C++ runtime.
grep -Eq 'paraview \(|libvtk9' <<< "$depends" || { echo "no VTK/ParaView dependency in: $depends"; exit 1; }
grep -q 'libstdc++6' <<< "$depends" || { echo "no libstdc++6 in: $depends"; exit 1; }

dpkg -x "$deb" "$WORK/root"
dpkg-deb -c "$deb" | awk '{print $6}' | grep -E 'bin/lps$|\.so$|\.plugins\.xml$|__init__\.py$|Config\.cmake$'
# The scratch root's own libraries first (the rpath finds them as well; this is the documented route).
export LD_LIBRARY_PATH="$(find "$WORK/root/usr/lib" -name 'libvtkLaplacianPyramidFilters.so*' -printf '%h' -quit)"
"$WORK/root/usr/bin/lps" --version
if [ -d "$WORK/root/usr/lib/python3/dist-packages/lps" ]; then
  PYTHONPATH="$WORK/root/usr/lib/python3/dist-packages" "$PYTHON" -c \
    "import lps; print('import lps:', lps.__file__, 'levels', lps.vtkLaplacianPyramidSignature().GetNumberOfLevels())"
fi
echo "deb test ok"
