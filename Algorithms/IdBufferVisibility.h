// The rendered visibility rule of best-view selection: which vertices an ID-buffer image shows.
//
// The ID buffer draws every triangle with its index + 1 as a flat 24-bit colour (red the low byte, 0 the
// background). A vertex v is visible when one of the 3×3 pixels around its projection shows a triangle that has v,
// or a vertex at exactly v's position, as a corner: the 3×3 window forgives the half-pixel rounding at silhouettes,
// and "a vertex at the same position" lets the copies of a seam vertex (patch meshes such as the teapot's 16-fold
// lid pole) share the one triangle that wins the tie at their pixel. RayVisibility.h is the exact reference.
#pragma once

#include "Types.h"

namespace lps
{

/// Vertex visibility from one ID-buffer image.
/// Inputs:  rgb         size × size pixels, 3 bytes each, row 0 at the bottom (OpenGL's read-back order)
///          size        the image's width and height in pixels
///          projection  4×4 row-major world → clip matrix of the view (x, y in [−1, 1] after dividing by w)
///          positions   n×3 vertex positions
///          corners     3 per triangle: the canonical vertex of each corner
///          canonical   per vertex: the canonical vertex of its position (the lowest-sorted vertex there)
///          count       the vertices 0..count−1 are tested (≤ n); the others, and any behind the eye, are 0
/// Output:  visible[v], n entries.
std::vector<unsigned char> idBufferVisibility(const unsigned char* rgb, int size, const double projection[16],
  const Points& positions, const std::vector<std::int32_t>& corners, const std::vector<std::int32_t>& canonical,
  std::size_t count, const ParallelFor& parallel = serialFor);

} // namespace lps
