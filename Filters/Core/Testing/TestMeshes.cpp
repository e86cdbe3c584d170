#include "TestMeshes.h"

#include <map>
#include <random>
#include <utility>

namespace lps
{
namespace test
{

Mesh icosphere(int levels, double radius)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::RowVector3d> p = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t },
    { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& q : p)
  {
    q.normalize();
  }
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> midpoint;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end())
      {
        return it->second;
      }
      p.push_back((p[a] + p[b]).normalized());
      return midpoint[key] = static_cast<int>(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& tri : f)
    {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({ tri[0], ab, ca });
      next.push_back({ tri[1], bc, ab });
      next.push_back({ tri[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    f = std::move(next);
  }
  Mesh mesh;
  mesh.positions.resize(static_cast<Eigen::Index>(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    mesh.positions.row(static_cast<Eigen::Index>(i)) = radius * p[i];
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  }
  return mesh;
}

bool onGridBorder(int cells, std::size_t vertex)
{
  const int x = static_cast<int>(vertex % (cells + 1));
  const int y = static_cast<int>(vertex / (cells + 1));
  return x == 0 || y == 0 || x == cells || y == cells;
}

Mesh planarGrid(int cells, double jitter)
{
  Mesh mesh;
  const int side = cells + 1;
  mesh.positions.resize(side * side, 3);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> offset(-jitter, jitter);
  for (int y = 0; y < side; ++y)
  {
    for (int x = 0; x < side; ++x)
    {
      const std::size_t v = static_cast<std::size_t>(y * side + x);
      const bool border = onGridBorder(cells, v);
      mesh.positions.row(static_cast<Eigen::Index>(v)) << x + (border ? 0.0 : offset(random)),
        y + (border ? 0.0 : offset(random)), 0.0;
    }
  }
  mesh.triangles.resize(2 * cells * cells, 3);
  Eigen::Index t = 0;
  for (int y = 0; y < cells; ++y)
  {
    for (int x = 0; x < cells; ++x)
    {
      const int a = y * side + x, b = a + 1, c = a + side, d = c + 1;
      mesh.triangles.row(t++) << a, b, d;
      mesh.triangles.row(t++) << a, d, c;
    }
  }
  return mesh;
}

} // namespace test
} // namespace lps
