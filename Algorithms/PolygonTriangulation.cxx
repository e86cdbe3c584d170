#include "PolygonTriangulation.h"

#include <limits>
#include <string>

namespace lps
{

Triangles fanTriangulate(const std::vector<std::int64_t>& offsets, const std::vector<std::int64_t>& connectivity)
{
  const std::size_t polygons = offsets.empty() ? 0 : offsets.size() - 1;
  std::int64_t triangleCount = 0;
  for (std::size_t p = 0; p < polygons; ++p)
  {
    const std::int64_t corners = offsets[p + 1] - offsets[p];
    if (corners < 3)
    {
      throw std::invalid_argument(
        "polygon " + std::to_string(p) + " has " + std::to_string(corners) + " corners; a face needs at least 3");
    }
    triangleCount += corners - 2;
  }
  Triangles triangles(triangleCount, 3);
  Eigen::Index t = 0;
  const auto narrow = [](std::int64_t id) {
    if (id < 0 || id > std::numeric_limits<std::int32_t>::max())
    {
      throw std::invalid_argument("vertex id " + std::to_string(id) + " is out of range");
    }
    return static_cast<std::int32_t>(id);
  };
  for (std::size_t p = 0; p < polygons; ++p)
  {
    const std::int64_t first = offsets[p];
    for (std::int64_t c = first + 1; c + 1 < offsets[p + 1]; ++c, ++t)
    {
      triangles(t, 0) = narrow(connectivity[first]);
      triangles(t, 1) = narrow(connectivity[c]);
      triangles(t, 2) = narrow(connectivity[c + 1]);
    }
  }
  return triangles;
}

} // namespace lps
