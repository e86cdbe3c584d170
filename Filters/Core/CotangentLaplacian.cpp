#include "CotangentLaplacian.h"

#include <algorithm>

namespace lps
{

void cornerCotangents(
  const Points& positions, const Triangles& triangles, std::vector<double>& cotangents, const ParallelFor& parallelFor)
{
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  cotangents.resize(3 * f);
  parallelFor(f, [&](std::size_t begin, std::size_t end) {
    for (std::size_t t = begin; t < end; ++t)
    {
      const Eigen::RowVector3d p[3] = { positions.row(triangles(t, 0)), positions.row(triangles(t, 1)),
        positions.row(triangles(t, 2)) };
      const Eigen::RowVector3d edge[3] = { p[2] - p[1], p[0] - p[2], p[1] - p[0] }; // edge[c] is opposite corner c
      const double twiceArea = edge[1].cross(edge[2]).norm();
      const double longest2 =
        std::max({ edge[0].squaredNorm(), edge[1].squaredNorm(), edge[2].squaredNorm() });
      const bool degenerate = !(twiceArea > DegenerateTriangleTolerance * longest2);
      for (int c = 0; c < 3; ++c)
      {
        // cot = (a·b) / |a×b| for the two edges a, b leaving corner c; |a×b| is the same for every corner.
        const Eigen::RowVector3d toNext = p[(c + 1) % 3] - p[c];
        const Eigen::RowVector3d toPrev = p[(c + 2) % 3] - p[c];
        cotangents[3 * t + c] = degenerate ? 0.0 : toNext.dot(toPrev) / twiceArea;
      }
    }
  });
}

void cotangentHighpass(const Points& positions, const Triangles& triangles, const MeshTopology& topology,
  const std::vector<double>& cotangents, Points& delta, const ParallelFor& parallelFor)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  delta.resize(positions.rows(), 3);
  const SparseRows& vt = topology.vertexTriangles;
  const SparseRows& ring = topology.oneRing;
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      Eigen::RowVector3d weighted = Eigen::RowVector3d::Zero();
      double weightSum = 0.0;
      for (std::int64_t k = vt.rowStart[i]; k < vt.rowStart[i + 1]; ++k)
      {
        const std::int32_t t = vt.column[k];
        // The corner of t at i. A triangle with i at several corners is degenerate (cotangents 0): it adds nothing.
        int c = 0;
        while (c < 3 && static_cast<std::size_t>(triangles(t, c)) != i)
        {
          ++c;
        }
        const int next = (c + 1) % 3;
        const int prev = (c + 2) % 3;
        // Edge (i, next) is opposite corner prev; edge (i, prev) is opposite corner next.
        const double wNext = cotangents[3 * t + prev];
        const double wPrev = cotangents[3 * t + next];
        weighted += wNext * positions.row(triangles(t, next)) + wPrev * positions.row(triangles(t, prev));
        weightSum += wNext + wPrev;
      }
      const Eigen::RowVector3d ci = positions.row(i);
      if (weightSum > 0.0)
      {
        delta.row(i) = ci - weighted / weightSum;
      }
      else if (ring.rowStart[i + 1] > ring.rowStart[i])
      {
        Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
        for (std::int64_t k = ring.rowStart[i]; k < ring.rowStart[i + 1]; ++k)
        {
          mean += positions.row(ring.column[k]);
        }
        mean /= static_cast<double>(ring.rowStart[i + 1] - ring.rowStart[i]);
        delta.row(i) = ci - mean;
      }
      else
      {
        delta.row(i).setZero();
      }
    }
  });
}

} // namespace lps
