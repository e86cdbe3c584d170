// Output paths checked before any work: a missing folder, an unwritable one or an unknown extension is reported
// at once, not after minutes of computing.
#pragma once

#include "MeshFileCheck.h"

#include <string>
#include <vector>

namespace lps
{
namespace cli
{

/// The mesh formats lps writes, by extension: .vtp (every array), .vtk (every array), .ply, .stl, .obj
/// (geometry only).
inline const std::vector<std::string> MeshOutputExtensions = { ".vtp", ".vtk", ".ply", ".stl", ".obj" };

/// The lower-case extension of path, with its dot ("" when none): the one the mesh reader uses.
using lps::lowerExtension;

/// Throws UsageError naming `option` unless path can be written: its folder exists and is writable, it is not a
/// folder itself, and (when `extensions` is not empty) its extension is one of them.
void checkOutputPath(const std::string& path, const std::string& option, const std::vector<std::string>& extensions);

/// Does the mesh format keep point and cell arrays (.vtp, .vtk)?
bool keepsArrays(const std::string& path);

} // namespace cli
} // namespace lps
