#include "TrianglePieces.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace lps
{
namespace test
{

std::vector<TrianglePiece> cutByTriangles(const Mesh& mesh, int count, unsigned seed)
{
  std::vector<TrianglePiece> pieces(count);
  std::mt19937 random(seed);
  for (int r = 0; r < count; ++r)
  {
    std::vector<Eigen::Index> mine;
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    {
      Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
      for (int c = 0; c < 3; ++c)
      {
        centroid += mesh.positions.row(mesh.triangles(t, c)) / 3.0;
      }
      const double angle = std::atan2(centroid[1], centroid[0]) + M_PI;
      if (std::min(count - 1, static_cast<int>(angle / (2.0 * M_PI) * count)) == r)
      {
        mine.push_back(t);
      }
    }
    std::vector<std::int64_t> used;
    for (const Eigen::Index t : mine)
    {
      for (int c = 0; c < 3; ++c)
      {
        used.push_back(mesh.triangles(t, c));
      }
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    std::shuffle(used.begin(), used.end(), random);
    TrianglePiece& piece = pieces[r];
    piece.ids = used;
    piece.positions.resize(static_cast<Eigen::Index>(used.size()), 3);
    std::vector<std::int32_t> local(static_cast<std::size_t>(mesh.positions.rows()), -1);
    for (std::size_t k = 0; k < used.size(); ++k)
    {
      piece.positions.row(static_cast<Eigen::Index>(k)) = mesh.positions.row(used[k]);
      local[used[k]] = static_cast<std::int32_t>(k);
    }
    piece.triangles.resize(static_cast<Eigen::Index>(mine.size()), 3);
    for (std::size_t k = 0; k < mine.size(); ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        piece.triangles(static_cast<Eigen::Index>(k), c) = local[mesh.triangles(mine[k], c)];
      }
    }
  }
  return pieces;
}

std::array<std::int64_t, 3> sortedCorners(std::array<std::int64_t, 3> corners)
{
  std::sort(corners.begin(), corners.end());
  return corners;
}

} // namespace test
} // namespace lps
