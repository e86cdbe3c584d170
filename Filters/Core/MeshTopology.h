// Connectivity tables of a triangle mesh, built once per mesh and reused by every pyramid level.
#pragma once

#include "Types.h"

namespace lps
{

/// Vertex-to-triangle incidence and the 1-ring of a triangle mesh.
struct MeshTopology
{
  /// Row v lists (as value-less SparseRows columns) the triangles with a corner at v, once per such corner.
  SparseRows vertexTriangles;
  /// Row v lists the distinct vertices sharing an edge with v (v itself excluded), ascending.
  SparseRows oneRing;
};

/// Builds the topology tables.
/// Inputs:  vertexCount  number of vertices (rows of the position matrix)
///          triangles    f×3 corner indices, each in [0, vertexCount)
/// Output:  the tables; a vertex used by no triangle has empty rows (an isolated vertex).
/// Throws std::invalid_argument when an index is out of range.
MeshTopology buildMeshTopology(std::size_t vertexCount, const Triangles& triangles);

/// Mean length of the distinct undirected edges of the triangles (edges joining a vertex to itself excluded),
/// measured on positions. Returns 0 when there is no such edge.
double meanEdgeLength(const Points& positions, const MeshTopology& topology);

/// Total area of the triangles, measured on positions.
double surfaceArea(const Points& positions, const Triangles& triangles);

} // namespace lps
