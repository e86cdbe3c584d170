// Label-swop segmentation of a mesh distributed over several processes.
//
// Steps 1–3 are local: each process computes N, D and the climb for the vertices it owns, on a piece that holds,
// after them, every vertex within nr hops with the triangles of those fewer than nr hops away (so their nr-balls
// and 1-rings are whole); a HaloExchange brings the halo's M, N, D and labels from their owners. A climb that
// leaves the piece ends where its owner's does: labels are exchanged until every process has resolved its own.
// Step 4 is global but small: the segment graph (one entry per exemplar and per common boundary) is gathered on one
// process, merged there by mergeSegments, and the final label of each exemplar sent back. Ties (equal heights,
// equal merge priorities) are broken by global vertex id, as the serial run breaks them by vertex index, so with
// global ids equal to the serial indices the result is the serial one.
// Implemented in LabelSwopSegmentation.cpp, beside the serial steps it shares.
#pragma once

#include "DistributedLaplacianPyramid.h"
#include "LabelSwopSegmentation.h"

namespace lps
{

/// True on every process when its argument is true on every process (collective).
using AllProcesses = std::function<bool(bool)>;

/// What one process contributes.
struct PieceSegmentation
{
  std::vector<double> variation, density; ///< N and D, n rows (the halo's from their owners)
  std::vector<std::int64_t> exemplar;     ///< the global id of each owned vertex's exemplar
  std::vector<std::int64_t> keys;         ///< the exemplars graph's segments stand for
  SegmentGraph graph;                     ///< this piece's part of the segment graph (indices into keys)
};

/// Steps 1–3 on a piece.
/// Inputs:  positions, triangles, owned  the piece as above; level  M for its n vertices (halo rows filled)
///          globalIds  n ids; options, exchange, all  as above
/// Throws std::invalid_argument on bad options or sizes (the same on every process).
PieceSegmentation segmentPiece(const Points& positions, const Triangles& triangles, const std::vector<double>& level,
  const std::vector<std::int64_t>& globalIds, std::size_t owned, const SegmentationOptions& options,
  const HaloExchange& exchange, const AllProcesses& all, const ParallelFor& parallelFor = serialFor);

/// The whole segment graph from every process's part (on the process that merges): segments numbered by
/// ascending exemplar id, which are returned in keys.
SegmentGraph combineSegmentGraphs(const std::vector<PieceSegmentation>& parts, std::vector<std::int64_t>& keys);

} // namespace lps
