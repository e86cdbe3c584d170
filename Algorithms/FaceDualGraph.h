// The faces' dual graph of a polygon mesh: each face's edge-neighbours, the centroid distance to each, and the cost of
// a boundary across their common edge (its length, cheaper where the edge is a concave crease). Built once per
// boundary smoothing and read by every cut (SegmentBoundaries.h).
#pragma once

#include "IdSpan.h"
#include "Types.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace lps
{

/// The dual graph in compressed rows: face f's links are [start[f], start[f + 1]).
struct DualGraph
{
  LargeVector<std::int64_t> start; ///< faces + 1
  LargeVector<std::int32_t> neighbour;
  LargeVector<double> distance; ///< centroid to centroid
  LargeVector<double> cut;      ///< the common edge's length × exp(−concave angle / crease angle)
  double meanEdgeLength = 0.0;  ///< over the mesh's distinct edges
};

/// Per face: its area, centroid (mean of its corners) and unit normal (Newell's; zero for a degenerate polygon).
struct FaceGeometry
{
  LargeVector<double> area;
  LargeVector<Eigen::Vector3d> centroid, normal;
};

/// The faces' geometry. offsets/connectivity: polygon f's corners are connectivity[offsets[f] .. offsets[f + 1]),
/// ids into the rows of positions.
FaceGeometry faceGeometry(IdSpan offsets, IdSpan connectivity, const Points& positions, const ParallelFor& parallelFor);

/// Concave dihedral angle (radians) between faces f and h that share an edge: the angle between their normals where
/// h rises on f's outer side, else 0.
double concaveAngle(const FaceGeometry& geometry, std::size_t f, std::size_t h);

/// The dual graph. Links: every pair of sides of one edge (an unordered vertex pair, a side a → b with a ≠ b) that
/// belong to two different polygons, one link per pair of sides (a non-manifold edge links each pair of its
/// polygons). cut = edge length × exp(−θ / creaseAngle), θ = concaveAngle(min face, max face) where the edge has
/// exactly two sides, of two polygons, in opposite directions, else θ = 0. Each face's links are in (edge's lower
/// vertex, higher vertex, other face) order. Vertex ids must fit 32 bits and there must be fewer than 2^31
/// polygons (smoothSegmentBoundaries checks both). The result does not depend on the number of threads.
DualGraph dualGraph(IdSpan offsets, IdSpan connectivity, const Points& positions, const FaceGeometry& geometry,
  double creaseAngle, const ParallelFor& parallelFor);

} // namespace lps
