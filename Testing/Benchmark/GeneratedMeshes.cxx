#include "GeneratedMeshes.h"

#include <cmath>
#include <unordered_map>

namespace lps
{
namespace bench
{

int frequencyForVertexCount(std::size_t vertices)
{
  return std::max(1, static_cast<int>(std::lround(std::sqrt((static_cast<double>(vertices) - 2.0) / 10.0))));
}

GeneratedMesh bumpyGeodesicSphere(int f)
{
  const double g = (1.0 + std::sqrt(5.0)) / 2.0; // golden ratio
  const double corner[12][3] = { { -1, g, 0 }, { 1, g, 0 }, { -1, -g, 0 }, { 1, -g, 0 }, { 0, -1, g }, { 0, 1, g },
    { 0, -1, -g }, { 0, 1, -g }, { g, 0, -1 }, { g, 0, 1 }, { -g, 0, -1 }, { -g, 0, 1 } };
  const int face[20][3] = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 }, { 1, 5, 9 },
    { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 }, { 3, 6, 8 },
    { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };

  const std::size_t vertexCount = 10 * static_cast<std::size_t>(f) * f + 2;
  GeneratedMesh mesh;
  mesh.positions.resize(static_cast<Eigen::Index>(vertexCount), 3);
  mesh.triangles.resize(20 * static_cast<Eigen::Index>(f) * f, 3);
  std::int32_t next = 0;
  // Points on icosahedron edges (and corners) are shared by faces: key them by (low corner, high corner, weight of
  // the high corner), so that every face finds the same id.
  std::unordered_map<std::uint64_t, std::int32_t> shared;
  const auto add = [&](const double p[3]) {
    const double r = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const double x = p[0] / r, y = p[1] / r, z = p[2] / r;
    const double bump = 1.0 + 0.05 * std::sin(6 * x) * std::sin(6 * y) * std::sin(6 * z);
    mesh.positions.row(next) << bump * x, bump * y, bump * z;
    return next++;
  };
  Eigen::Index t = 0;
  std::vector<std::int32_t> ids;
  for (const auto& abc : face)
  {
    const auto index = [f](int i, int j) { return static_cast<std::size_t>(i * (f + 1) + j); };
    ids.assign(static_cast<std::size_t>((f + 1) * (f + 1)), -1);
    for (int i = 0; i <= f; ++i)
    {
      for (int j = 0; i + j <= f; ++j)
      {
        const int w[3] = { f - i - j, i, j }; // weights of corners a, b, c
        double p[3];
        for (int a = 0; a < 3; ++a)
        {
          p[a] = (w[0] * corner[abc[0]][a] + w[1] * corner[abc[1]][a] + w[2] * corner[abc[2]][a]) / f;
        }
        // Nonzero (corner, weight) pairs: three for a face-interior point, two on an edge, one at a corner.
        int nonZero = 0;
        int vertex[3] = {}, weight[3] = {};
        for (int c = 0; c < 3; ++c)
        {
          if (w[c] > 0)
          {
            vertex[nonZero] = abc[c];
            weight[nonZero++] = w[c];
          }
        }
        if (nonZero == 3)
        {
          ids[index(i, j)] = add(p);
          continue;
        }
        if (nonZero == 2 && vertex[0] > vertex[1])
        {
          std::swap(vertex[0], vertex[1]);
          std::swap(weight[0], weight[1]);
        }
        const int lo = vertex[0];
        const int hi = nonZero == 2 ? vertex[1] : vertex[0];
        const int weightHi = nonZero == 2 ? weight[1] : 0;
        const std::uint64_t key = (static_cast<std::uint64_t>(lo) << 40) | (static_cast<std::uint64_t>(hi) << 20) |
          static_cast<std::uint64_t>(weightHi);
        const auto it = shared.find(key);
        ids[index(i, j)] = it != shared.end() ? it->second : (shared[key] = add(p));
      }
    }
    for (int i = 0; i < f; ++i)
    {
      for (int j = 0; i + j < f; ++j)
      {
        mesh.triangles.row(t++) << ids[index(i, j)], ids[index(i + 1, j)], ids[index(i, j + 1)];
        if (i + j + 1 < f)
        {
          mesh.triangles.row(t++) << ids[index(i + 1, j)], ids[index(i + 1, j + 1)], ids[index(i, j + 1)];
        }
      }
    }
  }
  if (static_cast<std::size_t>(next) != vertexCount || t != mesh.triangles.rows())
  {
    throw std::logic_error("geodesic sphere: wrong vertex or triangle count");
  }
  return mesh;
}

} // namespace bench
} // namespace lps
