// Segment boundaries that follow concave creases: an alpha-expansion smoothing of face labels.
//
// The climb and the merge place boundaries where the signature's basins meet, often an edge or two beside the
// crease a person would cut at (the minima rule: parts meet at concave creases). This step moves each boundary
// within a band of its first position to where it is short and concave, by minimising over face labels l
//
//   E(l) = Σ_f a_f d_f(l_f) / R  +  κ R Σ_{f~g, l_f ≠ l_g} ℓ_fg exp(−θ_fg / θ0)
//
//   a_f       the face's area
//   d_f(k)    the distance from face f to the nearest face of segment k in the input labels (0 in segment k), along
//             the dual graph (centroid to centroid); faces farther than R from k cannot take k, nor faces deeper
//             than half their own segment's depth (the largest distance from one of its faces to another
//             segment), so that no segment vanishes
//   R         the reach, a fraction of √(total area): how far a boundary may move; at most 32 mean edge lengths,
//             so that the cuts' cost per band face stops growing on fine meshes (the cap binds above about 90k
//             faces: on the 57 Princeton benchmark models, at most 54,874 faces, it never does; `lps segment
//             -n 8 --paper` on the benchmark spheres, segmentation only: 0.074–0.080 s per 100k faces at 200k
//             faces, 0.068–0.069 at 2M, 0.063–0.073 at 6M)
//   ℓ_fg, θ_fg the length of the edge faces f and g share and its concave dihedral angle (0 where convex, flat,
//             at a border, non-manifold or inconsistently oriented)
//   κ, θ0     how much a boundary's length costs against moving it, and the angle that makes an edge e times cheaper
//             to cut
//
// A boundary of length ℓ moved by δ pays about ℓ δ² / 2R: it moves to a crease (or straightens) when that is less
// than the κ R ℓ it saves, i.e. up to δ ≈ R √(2κ). Both terms scale with area, so E does not depend on the
// resolution. Minimised by alpha-expansion (Boykov, Veksler, Zabih 2001): for each label α in turn, the best choice
// of which faces switch to α is a minimum cut (MinimumCut.h) over the faces that may take α; cycles repeat until one
// lowers E by less than a fraction (cycleTolerance) of it. The result depends on the faces and labels, not on the order
// the faces come in.
#pragma once

#include "Types.h"

namespace lps
{

struct BoundarySmoothingOptions
{
  double reach = 0.16;         ///< R / √(total area), > 0
  double reachCapEdges = 32.0; ///< R is at most this many mean edge lengths (> 0; infinity: no cap)
  double smoothness = 2.0;     ///< κ > 0
  double creaseAngle = 0.26;   ///< θ0 in radians (15°), > 0
  int cycles = 4;              ///< at most this many passes over the labels, ≥ 1
  /// The passes end after one that lowers E by less than this fraction of E (≥ 0; 0: only when E stops falling).
  /// On fine meshes the later passes move few faces at the cost of the first: on the 2M-face benchmark sphere
  /// passes 2, 3 and 4 lowered E by 1.3e-3, 9.4e-5 and 1.9e-5 of it, each in about 0.22 s (pass 1: 0.36 s).
  double cycleTolerance = 5e-3;
};

/// Moves segment boundaries towards short, concave paths within the reach (see above).
/// Inputs:  offsets/connectivity  polygons, as PolygonTriangulation.h; positions; faceLabel  one label ≥ 0 per
///          polygon; options
/// Output:  the new face labels (each face keeps its label or takes a label within the reach). Every label keeps
///          faces, but a segment can come apart into pieces: run connectSegments (ConnectedSegments.h) after it.
/// A mesh of zero area, or one label, comes back unchanged.
/// Progress: after the dual graph, the candidates and each expansion move (the first pass over the labels is most
/// of the work); lps::Cancelled when it returns false.
/// parallelFor: the candidates of each label, the expansion moves of consecutive labels whose faces are not
/// within one face of each other, and the cuts of a move's connected pieces run concurrently; the labels do not
/// depend on it (the moves are the serial ones, applied in label order; a move's pieces share no pair term).
/// Throws std::invalid_argument on mismatched sizes, a negative label, a corner outside positions, bad options or
/// over 2^31 - 1 vertices or polygons.
std::vector<std::int32_t> smoothSegmentBoundaries(IdSpan offsets, IdSpan connectivity, const Points& positions,
  const std::vector<std::int32_t>& faceLabel, const BoundarySmoothingOptions& options = {},
  const ProgressCallback& progress = {}, const ParallelFor& parallelFor = serialFor);

} // namespace lps
