// Label-swop segmentation (the paper's Algorithm 2, in the reading of Documentation/segmentation.md).
//
//   M(v) = S_h(v), one level of the signature
//   N(v) = max over B(v, nr) of |M(v) − M(u)|                          local variation
//   D(v) = Σ_{u ∈ B(v, nr)} N(u) exp(−|v − u|² / 2σ²)                  density
//   B(v, nr) = the vertices within nr edge hops of v, v included
//   climb: each vertex follows its 1-ring neighbour of largest D while that D is larger; the local maximum reached
//          is its exemplar and its first label (ties between neighbours: the smaller id)
//   merge: while more than n labels remain, join one adjacent pair of segments, chosen by the MergeCriterion:
//     BoundaryDensity (the paper's step 4): the pair whose weakest common-boundary vertex (least height over the
//                     vertices of either segment on their common edges) has the largest height
//     SignatureWard:  the pair whose union least increases Σ (M − segment mean)², i.e. the least Ward cost
//                     n_a n_b / (n_a + n_b) · (μ_a − μ_b)² with n = vertex count, μ = mean M over the segment;
//                     with a crease weight c > 0, n_a n_b / (n_a + n_b) · ((μ_a − μ_b)² / V + c θ̄_ab): V = the
//                     vertex-weighted variance of the climb's segment means, θ̄_ab = the length-weighted mean
//                     concave dihedral angle (radians; convex and flat edges count 0) over the mesh edges that
//                     cross their common boundary, so that parts meeting at concave creases (the minima rule)
//                     merge last even when their signatures agree
//
// With vertex regions (the limbs of LimbRegions.h), each climb basin is split by region before the merge (parts
// below SegmentationOptions::regionShare of the basin stay with its largest part) and merges across regions come
// after all others.
// height = D in ExemplarMode::Maxima (the literal reading) and −D in ExemplarMode::Minima (its mirror: exemplars at
// local minima of D, i.e. part interiors, and the pair whose boundary's strongest vertex is weakest merges first).
// Why Ward exists: on the Princeton benchmark neither BoundaryDensity reading separates parts whose boundary D is
// no higher than tessellation noise in D (the cup's handle); the climb's basins do follow the parts, and merging them
// by their mean signature does (Documentation/segmentation.md has the measured table). Vertex counts, not areas, weight
// the means: a few huge triangles carry outsized S_h (δ grows with h²) and area weights let them dominate.
// Each merge is a lazy priority-queue step over the segment adjacency graph: O(E log E) in all, no rescans.
// Labels come out 0..segments−1 by decreasing vertex count (ties: the segment whose first vertex comes first).
#pragma once

#include "MeshTopology.h"

namespace lps
{

enum class ExemplarMode
{
  Maxima,
  Minima
};

enum class MergeCriterion
{
  BoundaryDensity,
  SignatureWard
};

struct SegmentationOptions
{
  int numberOfSegments = 2; ///< n ≥ 1
  int numberOfRings = 3;    ///< nr ≥ 0
  double sigma = 0.0;       ///< density kernel σ (> 0)
  ExemplarMode mode = ExemplarMode::Minima;
  MergeCriterion merge = MergeCriterion::SignatureWard;
  double creaseWeight = 0.0; ///< c ≥ 0: how much a concave common boundary raises the Ward cost (0: not at all)
  /// w ≥ 0: Ward's cost (with the crease and short-cut terms) × (1 + w θ_ab / θ̂) / (1 + w), θ_ab the common
  /// boundary's concave dihedral angle per unit length and θ̂ the same over all the graph's boundaries, so that a
  /// boundary along a crease costs more in proportion, however much the signatures differ. 0: not at all.
  double creaseFactor = 0.0;
  /// p ≥ 0, the short-cut rule: Ward's cost × (√min(n_a, n_b) / ℓ_ab)^p, n the vertex counts and ℓ_ab the total
  /// length of the mesh edges crossing the common boundary, so that a part joined by a narrow neck (a leg, a
  /// handle) merges later than patches that share a long boundary. 0: Ward's cost alone.
  double shortCutExponent = 0.0;
  /// In (0, 1]: with vertex regions (the limbs of LimbRegions.h), the part of a climb basin that lies in another
  /// region than the basin's largest part becomes a segment of its own when it holds at least this share of the
  /// basin's vertices (a smaller part joins the largest kept part it touches, else the basin's largest part). Merges
  /// across regions come after all others.
  double regionShare = 0.15;
};

struct SegmentationResult
{
  std::vector<std::int32_t> vertexLabel; ///< 0..segments−1
  int segments = 0;                      ///< n, or more when the mesh has more components than n
  int exemplars = 0;                     ///< labels after the climb, before merging
  /// Segments cut by geometry because the signature gave fewer than n (a flat or plateaued signature): the
  /// largest segment halved at its farthest vertex pair, until n; 0 when the signature gave n.
  int geometricSegments = 0;
  std::vector<double> variation; ///< N(v)
  std::vector<double> density;   ///< D(v)
};

/// A common boundary of segments a < b: its BoundaryDensity strength (the least height of its vertices), and over
/// the mesh edges that cross it, their total length and Σ length · concave dihedral angle.
struct SegmentEdge
{
  std::int32_t a, b;
  double strength;
  double length = 0.0;
  double concavity = 0.0;
};

/// The segments after the climb, numbered in the order of their exemplars' ids (merge ties go to lower numbers).
/// With vertex regions each segment is one region's part of a climb basin; without, a whole basin (region −1).
struct SegmentGraph
{
  std::vector<double> members;      ///< vertex count of each segment
  std::vector<double> levelSum;     ///< Σ M over it
  std::vector<std::int64_t> first;  ///< its smallest vertex id
  std::vector<SegmentEdge> edges;   ///< repeats allowed: the least strength counts
  std::vector<std::int64_t> basin;  ///< its exemplar's id; empty (with region) when there are no regions
  std::vector<std::int32_t> region; ///< its region, −1 for none
};

/// A segment's key, (exemplar, region) in one ordered number: its exemplar's id · kRegionKeyStride + region + 1.
constexpr std::int64_t kRegionKeyStride = 64;
constexpr int kMaximumRegions = static_cast<int>(kRegionKeyStride) - 1;
inline std::int64_t segmentKey(std::int64_t exemplar, std::int32_t region)
{
  return exemplar * kRegionKeyStride + region + 1;
}

/// The concave dihedral angle (radians, 0 where convex or flat) at the mesh edge (v, w) between its two triangles,
/// 0 at a border or non-manifold edge. The same whichever end is v, for any rotation of the triangles' corners.
double concaveDihedralAngle(
  const Points& positions, const Triangles& triangles, const MeshTopology& topology, std::int32_t v, std::int32_t w);

/// Step 4 alone: merges the graph's segments down to options.numberOfSegments (or its components) and numbers the
/// result 0.. by decreasing size, ties by first vertex. Returns each input segment's final label; segments = count.
/// The serial segmentation calls it, and a distributed one on the graph gathered from the processes.
/// With regions, first each basin's parts below options.regionShare of it join the largest part they touch among
/// the basin's kept ones (its largest and those of at least the share), else its largest part (ties: the lower
/// segment), taking that part's region; then merges between
/// segments of different regions wait until no other pair is left (a merged pair takes the region of its larger
/// side, −1 giving way to any region).
std::vector<std::int32_t> mergeSegments(const SegmentGraph& graph, const SegmentationOptions& options, int& segments);

/// What the segmentation needs of the mesh whatever the level and options: its topology (the crease angles) and
/// one-rings (the nr-balls, the climb, the boundaries). Built once, reused for other levels, n or rings.
struct SegmentationOperators
{
  MeshTopology topology;
  SparseRows oneRings;
};
SegmentationOperators buildSegmentationOperators(
  std::size_t vertexCount, const Triangles& triangles, const ParallelFor& parallelFor = serialFor);

/// Segments a triangle mesh from one level of its signature.
/// Inputs:  positions n×3; triangles; level: M(v) for every vertex; options
/// Throws std::invalid_argument on bad options or sizes.
SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const ParallelFor& parallelFor = serialFor);

/// The same with operators built earlier on this mesh (buildSegmentationOperators).
/// vertexRegion: empty, or each vertex's region in [−1, kMaximumRegions) (−1: none), e.g. limbRegions'.
SegmentationResult labelSwopSegmentation(const Points& positions, const Triangles& triangles,
  const std::vector<double>& level, const SegmentationOptions& options, const SegmentationOperators& operators,
  const ParallelFor& parallelFor = serialFor, const std::vector<std::int32_t>& vertexRegion = {});

/// Face labels: the majority label of each polygon's corners, ties to the smallest label.
/// Inputs:  offsets/connectivity as PolygonTriangulation.h, vertex labels. Output: one label per polygon.
std::vector<std::int32_t> majorityFaceLabels(
  IdSpan offsets, IdSpan connectivity, const std::vector<std::int32_t>& vertexLabel);

} // namespace lps
