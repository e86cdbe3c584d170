#include "SegmentFinishing.h"

#include "ConnectedSegments.h"
#include "SegmentBoundaries.h"

namespace lps
{

int finishSegmentLabels(const SegmentFinishing& finishing, IdSpan offsets, IdSpan corners, const Points& positions,
  std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel,
  const std::vector<std::int64_t>& vertexId)
{
  // A segment of a few vertices between others can hold no face after the majority vote: n asked are n returned.
  const auto fillEmpty = [&] {
    return fillEmptySegments(
      offsets, corners, static_cast<std::size_t>(positions.rows()), faceLabel, finishing.wanted, vertexId);
  };
  int filled = fillEmpty();
  // The 1M-vertex sphere, 6 segments: the smoothing is most of the finishing's time.
  constexpr double smoothingShare = 0.65;
  if (finishing.reach > 0.0)
  {
    BoundarySmoothingOptions smoothing;
    smoothing.reach = finishing.reach;
    smoothing.smoothness = finishing.smoothness;
    ProgressCallback smoothingProgress;
    if (finishing.progress)
    {
      smoothingProgress = [&](double fraction) { return finishing.progress(smoothingShare * fraction); };
    }
    faceLabel = smoothSegmentBoundaries(
      offsets, corners, positions, faceLabel, smoothing, smoothingProgress, finishing.parallelFor);
    filled +=
      fillEmpty(); // the smoothing keeps every segment (its depth limit); checked again at the cost of one count
  }
  if (finishing.progress && !finishing.progress(finishing.reach > 0.0 ? smoothingShare : 0.0))
  {
    throw Cancelled();
  }
  if (finishing.connect)
  {
    connectSegmentLabels(offsets, corners, positions, faceLabel, vertexLabel, vertexId);
  }
  else
  {
    vertexLabel = majorityVertexLabels(offsets, corners, faceLabel, vertexLabel);
  }
  return filled;
}

} // namespace lps
