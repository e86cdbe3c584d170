// Limb regions: the protrusions of a mesh (legs, tails, fingers, handles), each from its tip up to its root, for the
// segmentation's merge to keep apart (LabelSwopSegmentation.h). The signature's boundaries find where a limb's
// detail changes (a hoof, a knee) but not where a smooth leg joins a smooth body; the shape's geodesic distances do.
//
//   f(v)  = mean edge-path distance from v to K farthest-point sources        (average geodesic distance, AGD)
//   tips  = maxima of f whose persistence in the join tree of f (the drop in f to the saddle where the maximum's
//           branch meets a higher one; the highest point: the whole range) is ≥ persistence · (max f − min f); most
//           persistent first
//   L(t)  = length of the isoline {d = t} of the edge-path distance d from a tip, at 98 evenly spaced levels
//           t_i = i · max d / 99 (d linear over each triangle)
//   root  = past the tip's cap (from t_2, the first level after which L stops growing), the first level t_j where
//           L(t_j) > rootGrowth · min over the levels since the cap: where the cross-section starts to widen into
//           the body; then on up one level at a time while L(t_{j+1}) > L(t_j), L(t_j) < extensionShare · max over
//           t ≥ t_j of L(t), and flat(t_{j+1}) < plateFlatness, with
//   flat(t) = the rms over the isoline's segments of n · a (n the unit normal of the segment's triangle, a the normal
//           of the isoline's best-fit plane): 0 for a loop around a tube, 1 for a loop on a plate. So a limb that
//           widens gradually (a hind leg into its thigh) goes on up while its isoline wraps around the shape, and a
//           chair's leg stops where its isoline lies flat on the seat
//   limb  = the vertices with d ≤ t_{j−1} not yet in another limb, kept when t_{j−1} / √(its area) ≥ elongation
//           (a cap of a round body has 1/√π ≈ 0.56; legs, fingers and tentacles 1.0–1.6 on the benchmark models)
//
// Each connected component is analysed on its own; points no triangle uses are left out (limb −1). Above
// coarseVertices used vertices the analysis runs on a copy clustered on a voxel grid (at most coarseVertices
// clusters, each the mean of its vertices; clustering can join parts closer than a cell), and each vertex takes its
// cluster's limb: the cost is then bounded whatever the mesh size.
#pragma once

#include "Types.h"

namespace lps
{

struct LimbOptions
{
  int sources = 32;                   ///< K ≥ 1, the AGD's farthest-point sources per component
  double persistence = 0.1;           ///< in (0, 1]: a tip's least persistence, as a fraction of f's range
  double rootGrowth = 4.0;            ///< > 1: how much the cross-section widens at the root
  double elongation = 1.0;            ///< ≥ 0: the least root distance over √area of a limb
  double extensionShare = 0.4;        ///< in [0, 1]: past the root, L stays below this share of the widest (0: off)
  double plateFlatness = 0.55;        ///< in [0, 1]: past the root, the isoline's flatness stays below this
  int maximumLimbs = 6;               ///< ≥ 0; the 2 · maximumLimbs most persistent tips are tried
  std::size_t coarseVertices = 20000; ///< ≥ 100: the largest mesh analysed as it is
};

/// Inputs:  positions n×3 (finite), triangles (corners in [0, n); repeated corners allowed, such edges are skipped),
///          options as above
/// Output:  one value per vertex: its limb 0..k−1 (k ≤ maximumLimbs, in the order found) or −1 (no limb)
/// Throws std::invalid_argument on options out of range or corners out of range.
std::vector<std::int32_t> limbRegions(const Points& positions, const Triangles& triangles, const LimbOptions& options);

} // namespace lps
