// Evaluation metrics of the Princeton Segmentation Benchmark (Chen, Golovinskiy, Funkhouser, "A Benchmark for 3D
// Mesh Segmentation", SIGGRAPH 2009, section 4 "Evaluation Metrics"), comparing a computed per-face labelling S1
// with a ground truth S2.
// Every score is ≥ 0 and 0 means agreement; labels are any non-negative ints, compared only for equality.
//
// The conventions follow the benchmark's own evaluation code (segEval) where it differs from the paper's text:
//   Cut Discrepancy. Cut vertices: both ends of every edge whose incident faces carry different labels
//       (mesh boundary edges never cut). d(v, C) is the shortest path along mesh edges (Euclidean edge lengths)
//       from v to the nearest vertex of cut C, by multi-source Dijkstra. segEval pools both directions:
//           CD = (Σ_{v∈C1} d(v, C2) + Σ_{v∈C2} d(v, C1)) / (|C1| + |C2|) / avgRadius
//       (the paper writes the sum of the two directional means, DCD(S1⇒S2) + DCD(S2⇒S1), over avgRadius; both
//       directional means are reported too). avgRadius = Σ_f a_f ‖c_f − c‖ / Σ_f a_f with a_f, c_f a face's area
//       and centroid and c = Σ_f a_f c_f / Σ_f a_f: the mean distance of surface points to the area-weighted
//       centroid, one centroid sample per face (as GAPS' R3Mesh::AverageRadius).
//       Neither segmentation cut: 0 (identical). Only one cut: undefined (NaN), as segEval gives no score then.
//       Cut vertices with no path to the other cut (another connected component) are left out of the means.
//   Hamming distance, area-weighted as segEval: D_H(S1⇒S2) = Σ_{R2∈S2} ‖R2 \ R1*‖ with R1* the segment of
//       S1 overlapping R2 most; missing rate Rm = D_H(S1⇒S2)/A, false alarm rate Rf = D_H(S2⇒S1)/A,
//       A the total area; Hamming = (Rm + Rf)/2. (One segment for all: Rm = 0; one per face: Rf = 0.)
//   Rand Index, over pairs of faces (face counts, as segEval), reported as 1 − RI:
//       1 − RI = (Σ_i C(r_i,2) + Σ_j C(c_j,2) − 2 Σ_ij C(n_ij,2)) / C(F,2), n_ij the contingency table of the
//       face counts with row sums r_i, column sums c_j (segEval divides by C(F,2) with an integer (F−1)/2, which
//       differs by < 1/(F−1) relatively for even F; the exact C(F,2) is used here).
//   Consistency errors (Martin et al., ICCV 2001), per face and by face counts, as segEval reports them:
//       E(S1,S2,f) = |R(S1,f) \ R(S2,f)| / |R(S1,f)|, R(S,f) the segment of S holding f;
//       GCE = min(Σ_f E(S1,S2,f), Σ_f E(S2,S1,f)) / F,  LCE = Σ_f min(E(S1,S2,f), E(S2,S1,f)) / F.
//       Both are 0 whenever one segmentation refines the other (so for both trivial baselines).
// All tables are sparse (only the non-empty cells n_ij), so a comparison costs O((F + V) log F).
#pragma once

#include "Types.h"

#include <vector>

namespace lps
{

/// Scores of one comparison (or means over several ground truths); lower is better for every one.
struct SegmentationScores
{
  double cutDiscrepancy = 0.0;             ///< pooled as in segEval, in average radii; NaN when undefined
  double cutDistanceComputedToTruth = 0.0; ///< DCD(S1⇒S2): mean over S1's cut vertices, in average radii
  double cutDistanceTruthToComputed = 0.0; ///< DCD(S2⇒S1)
  double hamming = 0.0;                    ///< (Rm + Rf) / 2
  double hammingRm = 0.0;                  ///< missing rate D_H(S1⇒S2) / A
  double hammingRf = 0.0;                  ///< false alarm rate D_H(S2⇒S1) / A
  double randIndexError = 0.0;             ///< 1 − Rand Index
  double globalConsistencyError = 0.0;
  double localConsistencyError = 0.0;
};

/// What every comparison on one mesh reuses: face areas, the edge graph and the average radius.
struct SegmentationMesh
{
  std::size_t faceCount = 0;
  std::vector<double> faceAreas;
  double totalArea = 0.0;
  double averageRadius = 0.0;
  /// Distinct undirected edges (corners a ≠ b) with their lengths; edge e is shared by the faces
  /// edgeFaces[edgeFaceStart[e] .. edgeFaceStart[e+1]).
  std::vector<std::int32_t> edgeVertices; // 2 per edge
  std::vector<double> edgeLengths;
  std::vector<std::int64_t> edgeFaceStart;
  std::vector<std::int32_t> edgeFaces;
  /// Vertex adjacency along the edges (values: edge lengths), for the geodesic distances.
  SparseRows vertexNeighbours;
};

/// Builds the shared tables.
/// Inputs:  positions  n×3 vertex positions; triangles f×3 corner indices in [0, n), f ≥ 1
/// Throws std::invalid_argument for an empty mesh, an index out of range or a total area of 0.
SegmentationMesh prepareSegmentationMesh(const Points& positions, const Triangles& triangles);

/// Compares a computed segmentation with one ground truth.
/// Inputs:  mesh      from prepareSegmentationMesh
///          computed  S1, one non-negative label per face (in the triangles' order)
///          truth     S2, likewise
/// Throws std::invalid_argument when a labelling's size differs from the face count or a label is negative.
SegmentationScores compareSegmentations(
  const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed, const std::vector<std::int32_t>& truth);

/// The same for a single comparison, preparing the mesh on the way.
SegmentationScores compareSegmentations(const Points& positions, const Triangles& triangles,
  const std::vector<std::int32_t>& computed, const std::vector<std::int32_t>& truth);

/// The benchmark's score of one model: each score averaged over all its ground truths (the human segmentations);
/// the cut scores average the truths for which they are defined (NaN when none is).
/// Throws std::invalid_argument when truths is empty, or as compareSegmentations.
SegmentationScores evaluateSegmentation(const SegmentationMesh& mesh, const std::vector<std::int32_t>& computed,
  const std::vector<std::vector<std::int32_t>>& truths);

} // namespace lps
