#include "GeodesicBall.h"

#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>

namespace lps
{

std::vector<BallVertex> geodesicBall(
  const Points& positions, const SparseRows& oneRings, std::size_t source, double radius)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (oneRings.rows() != n)
  {
    throw std::invalid_argument(
      "the 1-rings have " + std::to_string(oneRings.rows()) + " rows for " + std::to_string(n) + " positions");
  }
  if (source >= n)
  {
    throw std::invalid_argument(
      "the ball's source vertex " + std::to_string(source) + " is outside [0, " + std::to_string(n) + ")");
  }
  if (!(radius >= 0.0))
  {
    throw std::invalid_argument("the ball's radius must be 0 or more, got " + std::to_string(radius));
  }

  // Only the vertices reached so far are stored: a small ball costs its own size, not the mesh's.
  struct Reached
  {
    double distance;
    bool settled;
  };
  std::unordered_map<std::int32_t, Reached> reached;
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> front;
  std::vector<BallVertex> ball;

  reached[static_cast<std::int32_t>(source)] = { 0.0, false };
  front.emplace(0.0, static_cast<std::int32_t>(source));
  while (!front.empty())
  {
    const auto [distance, v] = front.top();
    front.pop();
    Reached& state = reached[v];
    if (state.settled || distance > state.distance)
    {
      continue; // a stale entry: v was settled through a shorter path
    }
    state.settled = true;
    ball.push_back({ v, distance });
    for (std::int64_t k = oneRings.rowStart[v]; k < oneRings.rowStart[v + 1]; ++k)
    {
      const std::int32_t u = oneRings.column[k];
      const double through = distance + (positions.row(u) - positions.row(v)).norm();
      if (through > radius)
      {
        continue;
      }
      const auto [it, isNew] = reached.try_emplace(u, Reached{ through, false });
      if (isNew || (!it->second.settled && through < it->second.distance))
      {
        it->second.distance = through;
        front.emplace(through, u);
      }
    }
  }
  return ball;
}

} // namespace lps
