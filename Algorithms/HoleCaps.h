// Small holes capped for the robust signature: a hole changes the heat flow around it (the rim's coordinates
// diffuse inwards), so the signature next to it differs from the closed surface's; a cap (one centre vertex and a
// fan over the hole's rim) restores a closed neighbourhood. Large boundaries, the rim of an open cup or of a scan,
// are part of the shape and stay open. Documentation/robustness.md ("Holes") measures the effect.
#pragma once

#include "Types.h"

#include <cstdint>
#include <vector>

namespace lps
{

/// The default longest rim capped, as a fraction of √area: 1 caps a round hole of radius up to 0.16 √A (8% of the
/// area), and leaves the rim of a hemisphere (2.5 √A) or a disc (3.5 √A) open. The perturbation study's holes,
/// merged pairs included, have rims of 0.03–0.72 √A; 0.5 left some open (Documentation/robustness.md, "Holes").
inline constexpr double DefaultHoleCapPerimeter = 1.0;

/// The caps of a mesh's small holes: one centre vertex per cap, fanned to its rim.
struct HoleCaps
{
  Points centres;                     ///< caps×3: each cap's centre, vertex n + c of the capped mesh
  std::vector<std::int64_t> rimStart; ///< caps + 1 offsets into rim (empty when there is no cap)
  std::vector<std::int32_t> rim;      ///< the rim vertices of each cap, in the orientation of the triangles beside it

  std::size_t capCount() const { return static_cast<std::size_t>(this->centres.rows()); }
};

/// Finds the caps of every boundary loop whose length is at most maxPerimeter × √A (A the input's area).
/// Inputs:  positions     n×3 finite positions
///          triangles     f×3 corner indices in [0, n)
///          maxPerimeter  ≥ 0, in units of √A (0: no cap)
/// Output:  the caps, in the order of their rims' first edges (none where no loop qualifies)
/// A boundary edge is an edge of exactly one triangle; a loop follows the triangles' orientation, taking at a pinch
/// vertex (several rims meeting) the next unused rim edge, so that every rim edge is in one loop. A cap's centre is
/// the rim's length-weighted centroid. Edges of three or more triangles are not rims; a chain that does not close
/// (inconsistent orientation) is left open.
/// Throws std::invalid_argument for a negative or non-finite maxPerimeter or a corner outside the vertices.
HoleCaps findHoleCaps(
  const Points& positions, const Triangles& triangles, double maxPerimeter = DefaultHoleCapPerimeter);

/// The capped mesh: positions followed by the caps' centres; triangles followed by each cap's fan, one triangle
/// (b, a, centre) per rim edge a → b, oriented as the triangle beside the rim.
void capMesh(const Points& positions, const Triangles& triangles, const HoleCaps& caps, Points& cappedPositions,
  Triangles& cappedTriangles);

} // namespace lps
