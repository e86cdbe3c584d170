#include "BoxUnion.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace lps
{

std::array<double, 6> boxUnion(const std::vector<double>& boxes)
{
  if (boxes.size() % 6 != 0)
  {
    throw std::invalid_argument("boxes come as 6 numbers each");
  }
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::array<double, 6> result = { inf, -inf, inf, -inf, inf, -inf };
  for (std::size_t b = 0; b < boxes.size(); b += 6)
  {
    if (!(boxes[b] <= boxes[b + 1]))
    {
      continue;
    }
    for (int a = 0; a < 3; ++a)
    {
      result[2 * a] = std::min(result[2 * a], boxes[b + 2 * a]);
      result[2 * a + 1] = std::max(result[2 * a + 1], boxes[b + 2 * a + 1]);
    }
  }
  return result;
}

} // namespace lps
