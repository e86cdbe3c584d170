#include "IdBufferVisibility.h"

#include <cmath>

namespace lps
{

std::vector<unsigned char> idBufferVisibility(const unsigned char* rgb, int size, const double projection[16],
  const Points& positions, const std::vector<std::int32_t>& corners, const std::vector<std::int32_t>& canonical,
  std::size_t count, const ParallelFor& parallel)
{
  const double* m = projection;
  const auto idAt = [&](int x, int y) -> std::int64_t {
    const unsigned char* p = rgb + 3 * (static_cast<std::size_t>(y) * size + x);
    return (static_cast<std::int64_t>(p[0]) | (static_cast<std::int64_t>(p[1]) << 8) |
             (static_cast<std::int64_t>(p[2]) << 16)) -
      1;
  };
  const std::int64_t f = static_cast<std::int64_t>(corners.size() / 3);
  std::vector<unsigned char> visible(static_cast<std::size_t>(positions.rows()), 0);
  parallel(count, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      const double* p = positions.data() + 3 * v;
      const double w = m[12] * p[0] + m[13] * p[1] + m[14] * p[2] + m[15];
      if (!(w > 0.0))
      {
        continue;
      }
      const double nx = (m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3]) / w;
      const double ny = (m[4] * p[0] + m[5] * p[1] + m[6] * p[2] + m[7]) / w;
      const int px = static_cast<int>(std::floor(0.5 * (nx + 1.0) * size));
      const int py = static_cast<int>(std::floor(0.5 * (ny + 1.0) * size));
      const std::int32_t vertex = canonical[v];
      for (int dy = -1; dy <= 1 && !visible[v]; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          const int x = px + dx, y = py + dy;
          if (x < 0 || y < 0 || x >= size || y >= size)
          {
            continue;
          }
          const std::int64_t t = idAt(x, y);
          if (t >= 0 && t < f &&
            (corners[3 * t] == vertex || corners[3 * t + 1] == vertex || corners[3 * t + 2] == vertex))
          {
            visible[v] = 1;
            break;
          }
        }
      }
    }
  });
  return visible;
}

} // namespace lps
