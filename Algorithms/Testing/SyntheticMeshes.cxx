#include "SyntheticMeshes.h"

#include "ViewSphere.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <map>
#include <random>
#include <utility>

namespace lps
{
namespace test
{

Mesh icosphere(int levels, double radius)
{
  Mesh mesh;
  subdividedIcosahedron(levels, mesh.positions, mesh.triangles);
  mesh.positions *= radius;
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

Mesh surfaceOfRevolution(const std::function<double(double)>& radius, double x0, double x1, double spacing)
{
  // Arc length of the profile, on a fine polyline.
  const int samples = 20000;
  std::vector<double> xs(samples + 1), arc(samples + 1, 0.0);
  for (int i = 0; i <= samples; ++i)
  {
    xs[i] = x0 + (x1 - x0) * i / samples;
    if (i > 0)
    {
      arc[i] = arc[i - 1] + std::hypot(xs[i] - xs[i - 1], radius(xs[i]) - radius(xs[i - 1]));
    }
  }
  const int rings = std::max(2, static_cast<int>(std::lround(arc.back() / spacing)));
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<std::int32_t, 3>> faces;
  points.push_back({ x0, 0.0, 0.0 });
  std::vector<std::int32_t> previous{ 0 };
  const double pi = std::acos(-1.0);
  for (int k = 1; k <= rings; ++k)
  {
    std::vector<std::int32_t> ring;
    if (k == rings)
    {
      points.push_back({ x1, 0.0, 0.0 });
      ring.push_back(static_cast<std::int32_t>(points.size() - 1));
    }
    else
    {
      const double target = arc.back() * k / rings;
      const auto it = std::lower_bound(arc.begin(), arc.end(), target);
      const double x = xs[static_cast<std::size_t>(it - arc.begin())];
      const double r = radius(x);
      const int count = std::max(3, static_cast<int>(std::lround(2.0 * pi * r / spacing)));
      const double offset = (k % 2) * 0.5; // stagger neighbouring rings
      for (int j = 0; j < count; ++j)
      {
        const double angle = 2.0 * pi * (j + offset) / count;
        points.push_back({ x, r * std::cos(angle), r * std::sin(angle) });
        ring.push_back(static_cast<std::int32_t>(points.size() - 1));
      }
    }
    // Zip the previous ring A to this ring B by angle: (A[a], B[b], A[a+1]) advances A, (A[a], B[b], B[b+1])
    // advances B, whichever next vertex comes first; each edge then appears once in each direction. A pole has no
    // edges of its own.
    const double angleA = 2.0 * pi / static_cast<double>(previous.size()), angleB = 2.0 * pi / ring.size();
    const double offsetA = ((k - 1) % 2) * 0.5, offsetB = (k % 2) * 0.5;
    const std::size_t na = previous.size(), nb = ring.size();
    std::size_t a = na == 1 ? na : 0, b = nb == 1 ? nb : 0;
    while (a < na || b < nb)
    {
      const bool advanceA = b == nb || (a < na && (a + 1 + offsetA) * angleA < (b + 1 + offsetB) * angleB);
      if (advanceA)
      {
        faces.push_back({ previous[a % na], ring[b % nb], previous[(a + 1) % na] });
        ++a;
      }
      else
      {
        faces.push_back({ previous[a % na], ring[b % nb], ring[(b + 1) % nb] });
        ++b;
      }
    }
    previous = ring;
  }
  Mesh mesh;
  mesh.positions.resize(static_cast<Eigen::Index>(points.size()), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    mesh.positions.row(static_cast<Eigen::Index>(i)) << points[i][0], points[i][1], points[i][2];
  }
  mesh.triangles.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
  {
    mesh.triangles.row(static_cast<Eigen::Index>(i)) << faces[i][0], faces[i][1], faces[i][2];
  }
  return mesh;
}

} // namespace test
} // namespace lps
