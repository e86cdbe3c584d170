#include "CotangentLaplacian.h"

#include <algorithm>

namespace lps
{

void cornerCotangents(
  const Points& positions, const Triangles& triangles, LargeVector<double>& cotangents, const ParallelFor& parallelFor)
{
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  cotangents.resize(3 * f);
  const double* p = positions.data();
  const std::int32_t* corner = triangles.data();
  double* cot = cotangents.data();
  parallelFor(f, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
    {
      const double* p0 = p + 3 * static_cast<std::size_t>(corner[3 * t]);
      const double* p1 = p + 3 * static_cast<std::size_t>(corner[3 * t + 1]);
      const double* p2 = p + 3 * static_cast<std::size_t>(corner[3 * t + 2]);
      // e[c] is the edge opposite corner c: e0 = p2 − p1, e1 = p0 − p2, e2 = p1 − p0.
      const double e0[3] = { p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2] };
      const double e1[3] = { p0[0] - p2[0], p0[1] - p2[1], p0[2] - p2[2] };
      const double e2[3] = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
      const double cx = e1[1] * e2[2] - e1[2] * e2[1];
      const double cy = e1[2] * e2[0] - e1[0] * e2[2];
      const double cz = e1[0] * e2[1] - e1[1] * e2[0];
      const double twiceArea = std::sqrt(cx * cx + cy * cy + cz * cz);
      const double l0 = e0[0] * e0[0] + e0[1] * e0[1] + e0[2] * e0[2];
      const double l1 = e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2];
      const double l2 = e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2];
      const bool degenerate = !(twiceArea > DegenerateTriangleTolerance * std::max(l0, std::max(l1, l2)));
      // cot at corner c = (a·b) / |a×b| for the edges a = e[c+2], b = −e[c+1] leaving c; |a×b| = twice the area.
      const double inverseArea = degenerate ? 0.0 : 1.0 / twiceArea;
      const auto dot = [](const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
      cot[3 * t] = -dot(e1, e2) * inverseArea;
      cot[3 * t + 1] = -dot(e2, e0) * inverseArea;
      cot[3 * t + 2] = -dot(e0, e1) * inverseArea;
    }
  });
}

void cotangentHighpass(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const LargeVector<double>& cotangents, Points& delta, const ParallelFor& parallelFor)
{
  delta.resize(positions.rows(), 3);
  forEachHighpass(positions, triangles, topology, cotangents, parallelFor, [&delta](std::size_t i, const double* d) {
    delta(static_cast<Eigen::Index>(i), 0) = d[0];
    delta(static_cast<Eigen::Index>(i), 1) = d[1];
    delta(static_cast<Eigen::Index>(i), 2) = d[2];
  });
}

} // namespace lps
