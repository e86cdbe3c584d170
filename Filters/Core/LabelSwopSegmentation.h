// Label-swop segmentation (the paper's Algorithm 2, as fixed by issue 5).
//
//   M(v) = S_h(v), one level of the signature
//   N(v) = max over B(v, nr) of |M(v) − M(u)|                          local variation
//   D(v) = Σ_{u ∈ B(v, nr)} N(u) exp(−|v − u|² / 2σ²)                  density
//   B(v, nr) = the vertices within nr edge hops of v, v included
//   climb: each vertex follows its 1-ring neighbour of largest D while that D is larger; the local maximum reached
//          is its exemplar and its first label (ties between neighbours: the smaller id)
//   merge: while more than n labels remain, join the adjacent pair whose weakest common-boundary vertex (least D
//          over the vertices of either segment on their common edges) has the largest D
//
// ExemplarMode::Maxima is that literal reading. ExemplarMode::Minima is its mirror: exemplars at local minima of D
// (part interiors) and the pair whose boundary's strongest vertex is weakest merges first — the same algorithm run on
// −D. Labels come out 0..segments−1 by decreasing segment size (ties: the smaller first vertex).
#pragma once

#include "MeshTopology.h"

namespace lps
{

enum class ExemplarMode
{
  Maxima,
  Minima
};

struct SegmentationOptions
{
  int numberOfSegments = 2; ///< n ≥ 1
  int numberOfRings = 3;    ///< nr ≥ 0
  double sigma = 0.0;       ///< density kernel σ (> 0)
  ExemplarMode mode = ExemplarMode::Maxima;
};

struct SegmentationResult
{
  std::vector<std::int32_t> vertexLabel; ///< 0..segments−1
  int segments = 0;                      ///< n, or more when the mesh has more components than n
  int exemplars = 0;                     ///< labels after the climb, before merging
  std::vector<double> variation;         ///< N(v)
  std::vector<double> density;           ///< D(v)
};

/// Segments a triangle mesh from one level of its signature.
/// Inputs:  positions n×3; triangles; level: M(v) for every vertex; options
/// Throws std::invalid_argument on bad options or sizes.
SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const ParallelFor& parallelFor = serialFor);

/// Face labels: the majority label of each polygon's corners, ties to the smallest label.
/// Inputs:  offsets/connectivity as PolygonTriangulation.h, vertex labels. Output: one label per polygon.
std::vector<std::int32_t> majorityFaceLabels(const std::vector<std::int64_t>& offsets,
  const std::vector<std::int64_t>& connectivity, const std::vector<std::int32_t>& vertexLabel);

} // namespace lps
