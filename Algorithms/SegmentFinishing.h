// What happens to a segmentation's face labels after the climb and merge: segments left without a face filled by
// geometry, boundary smoothing (SegmentBoundaries.h), islands absorbed (ConnectedSegments.h); the point labels then
// follow the faces. The serial filter runs it on its mesh; a distributed run on process 0 over the gathered polygons
// (DistributedSegmentation.h, finishDistributedSegments).
#pragma once

#include "Types.h"

#include <cstdint>
#include <vector>

namespace lps
{

/// The steps and their settings (the segmentation filter's ConnectSegments, BoundaryReach, BoundarySmoothness and
/// NumberOfSegments; it always sets all of them).
struct SegmentFinishing
{
  bool connect = true;     ///< islands absorbed: each label one edge-connected piece
  double reach = 0.0;      ///< boundary smoothing's reach (BoundarySmoothingOptions); 0: no smoothing
  double smoothness = 2.0; ///< its length cost
  int wanted = 0;          ///< n: labels 0..n−1 left without a face are filled by geometry
  ProgressCallback progress;
  ParallelFor parallelFor = serialFor;

  /// False when the face labels would come back unchanged (no smoothing, no connecting).
  bool changesFaces() const { return this->connect || this->reach > 0.0; }
};

/// Runs the steps on a whole mesh.
/// Inputs:  offsets, corners  polygons as for connectSegments; positions  the mesh's vertices
///          faceLabel         one label per polygon (replaced)
///          vertexLabel       one label per vertex (replaced: the majority of its polygons' labels)
///          vertexId          ids breaking ties in place of vertex indices (empty: the indices), so that any
///                            numbering of the same mesh gives the same labels
/// Output:  the number of labels filled by geometry. Throws Cancelled when progress asks to stop.
int finishSegmentLabels(const SegmentFinishing& finishing, IdSpan offsets, IdSpan corners, const Points& positions,
  std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel,
  const std::vector<std::int64_t>& vertexId = {});

} // namespace lps
