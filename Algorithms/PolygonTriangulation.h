// Polygons to triangles, for meshes that carry quads or larger polygons.
#pragma once

#include "Types.h"

namespace lps
{

/// Fan-triangulates polygons: (p0, p1, p2), (p0, p2, p3), ..., (p0, p[k-2], p[k-1]); a triangle stays as it is.
/// Exact for convex polygons, which is what mesh files hold; a non-convex polygon's fan may overlap itself.
/// Inputs:  offsets  polygon p has corners connectivity[offsets[p] .. offsets[p+1])
///          connectivity  corner vertex ids
/// Output:  triangles, in polygon order. Throws std::invalid_argument for a polygon with fewer than 3 corners.
Triangles fanTriangulate(const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& connectivity);

} // namespace lps
