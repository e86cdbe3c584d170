// Label-swop segmentation of a mesh distributed over several processes.
//
// Steps 1–3 are local: each process computes N, D and the climb for the vertices it owns, on a piece that holds,
// after them, every vertex within nr hops with the triangles of those fewer than nr hops away (so their nr-balls
// and 1-rings are whole); a HaloExchange brings the halo's M, N, D and labels from their owners. A climb that
// leaves the piece ends where its owner's does: labels are exchanged until every process has resolved its own.
// Step 4 is global but small: the segment graph (one entry per exemplar and per common boundary) is gathered on one
// process, merged there by mergeSegments, and the final label of each exemplar sent back. Ties (equal heights,
// equal merge priorities) are broken by global vertex id, as the serial run breaks them by vertex index, so with
// global ids equal to the serial indices the result is the serial one. The label finishing (SegmentFinishing.h) runs
// the same way on process 0, over the polygons gathered there.
// segmentPiece and combineSegmentGraphs are implemented in LabelSwopSegmentation.cxx, beside the serial steps they
// share; the steps over a Communicator in DistributedSegmentation.cxx.
#pragma once

#include "Communicator.h"
#include "DistributedLaplacianPyramid.h"
#include "LabelSwopSegmentation.h"
#include "SegmentFinishing.h"

namespace lps
{

/// True on every process when its argument is true on every process (collective).
using AllProcesses = std::function<bool(bool)>;

/// What one process contributes.
struct PieceSegmentation
{
  std::vector<double> variation, density; ///< N and D, n rows (the halo's from their owners)
  std::vector<std::int64_t> keyOf;        ///< each owned vertex's segmentKey (its exemplar's global id, its region)
  std::vector<std::int64_t> keys;         ///< the keys of the graph's segments
  SegmentGraph graph;                     ///< this piece's part of the segment graph (indices into keys)
};

/// Steps 1–3 on a piece.
/// Inputs:  positions, triangles, owned  the piece as above; level  M for its n vertices (halo rows filled)
///          globalIds  n ids; options, exchange, all  as above
///          vertexRegion  empty, or the region of each of the n vertices (halo rows filled), as labelSwopSegmentation's
/// Throws std::invalid_argument on bad options or sizes (the same on every process).
PieceSegmentation segmentPiece(const Points& positions, const Triangles& triangles, const std::vector<double>& level,
  const std::vector<std::int64_t>& globalIds, std::size_t owned, const SegmentationOptions& options,
  const HaloExchange& exchange, const AllProcesses& all, const ParallelFor& parallelFor = serialFor,
  const std::vector<std::int32_t>& vertexRegion = {});

/// The whole segment graph from every process's part (on the process that merges): segments numbered by
/// ascending key, which are returned in keys (with regions, the graph's basin and region from them).
SegmentGraph combineSegmentGraphs(const std::vector<PieceSegmentation>& parts, std::vector<std::int64_t>& keys);

/// Step 4 over the processes (collective): every process's part of the segment graph goes to process 0, which
/// combines and merges them (mergeSegments); every process gets the final labels of its exemplars.
/// Inputs:  piece    this process's segmentPiece result; options as for segmentPiece
/// Output:  the final label of each owned vertex; segments  the number of segments, on every process
std::vector<std::int32_t> mergeDistributedSegments(
  const Communicator& group, const PieceSegmentation& piece, const SegmentationOptions& options, int& segments);

/// finishSegmentLabels on the whole distributed mesh (collective): every process sends its polygons (corners as
/// global ids), their labels and its points to process 0, which finishes the whole mesh (its vertices in ascending
/// id order, each polygon once, ties broken by id) and answers each process with its polygons' and points' labels.
/// Equal ids therefore give the serial labels.
/// Inputs:  pointIds, positions  the global id and position of each point of this process's polygons
///          offsets, corners     its polygons, corners indexing those points (a polygon may be on several processes)
///          faceLabel            their labels; vertexLabel  one per point (replaced: the finished point labels)
///          finishing            its progress callback is not called (processes other than 0 would wait)
/// Output:  the polygons' finished labels; filled  the labels filled by geometry on process 0, 0 elsewhere
std::vector<std::int32_t> finishDistributedSegments(const Communicator& group, const SegmentFinishing& finishing,
  const std::vector<std::int64_t>& pointIds, const Points& positions, IdSpan offsets, IdSpan corners,
  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel, int& filled);

} // namespace lps
