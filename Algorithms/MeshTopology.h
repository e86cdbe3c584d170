// Connectivity tables of a triangle mesh, built once per mesh and reused by every pyramid level.
#pragma once

#include "Types.h"

namespace lps
{

/// Vertex-to-triangle incidence of a triangle mesh.
struct MeshTopology
{
  /// Row v lists the triangles with a corner at v (as the columns of value-less sparse rows), once per such
  /// corner; a vertex used by no triangle (an isolated vertex) has an empty row.
  SparseRows vertexTriangles;
};

/// Builds the incidence table.
/// Inputs:  vertexCount  number of vertices (rows of the position matrix)
///          triangles    f×3 corner indices, each in [0, vertexCount)
/// Throws std::invalid_argument when an index is out of range.
MeshTopology buildMeshTopology(
  std::size_t vertexCount, const Triangles& triangles, const ParallelFor& parallelFor = serialFor);

/// The 1-ring of v: the distinct vertices sharing a triangle edge with v (v itself excluded), ascending.
void gatherOneRing(
  std::size_t v, const Triangles& triangles, const MeshTopology& topology, std::vector<std::int32_t>& ring);

/// Every vertex's 1-ring as sparse rows (value-less), rows as gatherOneRing gives them.
SparseRows buildOneRings(
  const Triangles& triangles, const MeshTopology& topology, const ParallelFor& parallelFor = serialFor);

/// Mean length of the distinct undirected edges of the triangles (an edge shared by several triangles counts once;
/// edges joining a vertex to itself are excluded), measured on positions. 0 when there is no such edge.
/// The result does not depend on the thread count.
double meanEdgeLength(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const ParallelFor& parallelFor = serialFor);

/// Total area of the triangles, measured on positions.
double surfaceArea(const Points& positions, const Triangles& triangles);

} // namespace lps
