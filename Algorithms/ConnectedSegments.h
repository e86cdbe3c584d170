// Connected segments: every segment one edge-connected piece of faces.
//
// Face labels taken from vertex labels (the majority of each face's corners) can split a segment into islands: a
// vertex segment one vertex wide, or two segments whose basins interleave, leaves faces of one label on both sides
// of another. Users see speckled parts, and the benchmark's cut discrepancy counts every island's rim as a cut.
//   pieces: the edge-connected components of the faces of each label (faces that share an edge, the two corners
//           of one side of each, are connected; a non-manifold edge connects all its faces)
//   keep:   each label's piece of largest area
//   absorb: the other pieces (islands), smallest area first, each join the neighbouring piece they share the
//           longest boundary with (total edge length) and take its label; pieces of one label that touch after a
//           join become one. A piece with no neighbour (a whole mesh component) takes a new label of its own.
// Every label that had faces keeps its largest piece, so the count of labels stays the same (plus those new
// labels). Ties (equal areas, equal boundary lengths) go to the piece whose smallest face key comes first, a face's
// key being its sorted corner ids: the result depends on the faces and ids, not on the order the faces come in,
// which is what lets a distributed run gather its pieces' faces in any order and match the serial result.
// Cost: O(F log F) for sorting faces and edges, plus O(B log B) for the joins over the B boundaries of pieces.
#pragma once

#include "Types.h"

namespace lps
{

/// Joins each label's islands to their neighbours so that every label's faces form one edge-connected piece.
/// Inputs:  offsets/connectivity  polygons, as PolygonTriangulation.h (corner ids index positions' rows)
///          positions  vertex positions (for areas and edge lengths)
///          faceLabel  one label ≥ 0 per polygon
///          vertexId   the id of each vertex for tie-breaking (empty: the row index)
/// Output:  the new face labels; labels keep their numbers, a new label (for a piece without neighbours) is the
///          largest label + 1, + 2, ...
/// Throws std::invalid_argument on mismatched sizes, a negative label or a corner outside positions.
std::vector<std::int32_t> connectSegments(IdSpan offsets, IdSpan connectivity, const Points& positions,
  const std::vector<std::int32_t>& faceLabel, const std::vector<std::int64_t>& vertexId = {});

/// Gives every label 0..wanted−1 faces, as far as there are faces: while one of them holds none, the label with the
/// most faces (ties: the smaller) is halved by geometry. The halves: from the first face of the label's largest
/// edge-connected piece, the farthest face a of it by edge-adjacent hops within the label; from a, the farthest b;
/// the faces nearer b than a take the smallest empty label, the others (and the label's other pieces) keep theirs.
/// Labels ≥ wanted (components beyond n) are not cut. Ties of "first" and "farthest" go by sorted corner ids, so any
/// numbering of the faces or (with vertexId) of the vertices gives the same halves. Returns the number of labels
/// filled (0: unchanged).
/// Inputs as connectSegments; faceLabel is changed in place.
int fillEmptySegments(IdSpan offsets, IdSpan connectivity, std::size_t vertexCount,
  std::vector<std::int32_t>& faceLabel, int wanted, const std::vector<std::int64_t>& vertexId = {});

/// The number of (label, piece) pairs beyond one per label: 0 exactly when every label's faces are edge-connected.
/// Inputs as connectSegments.
std::size_t countSegmentIslands(
  IdSpan offsets, IdSpan connectivity, std::size_t vertexCount, const std::vector<std::int32_t>& faceLabel);

/// Vertex labels from face labels: the label most of a vertex's polygons carry, ties to the smaller label; a vertex
/// on no polygon keeps its entry of vertexLabel (which sets the count of vertices).
std::vector<std::int32_t> majorityVertexLabels(IdSpan offsets, IdSpan connectivity,
  const std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t> vertexLabel);

/// What the segmentation filter does after taking face labels from vertex labels: connectSegments, then the vertex
/// labels from the new face labels (majorityVertexLabels), then both renumbered 0.. by decreasing vertex count
/// (ties: the label whose smallest vertex id is smaller), as the segmentation numbers its labels. The vertex labels
/// are voted again after a renumbering (a tied vertex takes the smaller of the new numbers), so that they are the
/// majority of the output's face labels; at most 8 such passes.
/// Inputs as connectSegments; vertexLabel  one label ≥ 0 per vertex. Outputs: faceLabel and vertexLabel, replaced.
void connectSegmentLabels(IdSpan offsets, IdSpan connectivity, const Points& positions,
  std::vector<std::int32_t>& faceLabel, std::vector<std::int32_t>& vertexLabel,
  const std::vector<std::int64_t>& vertexId = {});

} // namespace lps
