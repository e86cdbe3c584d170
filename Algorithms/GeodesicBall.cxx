#include "GeodesicBall.h"

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>

namespace lps
{
namespace
{
void checkMesh(const Points& positions, const SparseRows& oneRings)
{
  if (oneRings.rows() != static_cast<std::size_t>(positions.rows()))
  {
    throw std::invalid_argument("the 1-rings have " + std::to_string(oneRings.rows()) + " rows for " +
      std::to_string(positions.rows()) + " positions");
  }
}

void checkBall(std::size_t n, std::size_t source, double radius)
{
  if (source >= n)
  {
    throw std::invalid_argument(
      "the ball's source vertex " + std::to_string(source) + " is outside [0, " + std::to_string(n) + ")");
  }
  if (!(radius >= 0.0))
  {
    throw std::invalid_argument("the ball's radius must be 0 or more, got " + std::to_string(radius));
  }
}

struct Reached
{
  double distance;
  bool settled;
};

/// Dijkstra from source stopped at radius, into ball. Store maps a vertex to its Reached state: reach(u, d) returns
/// {state, isNew}, inserting {d, false} when u was not reached yet; state(v) returns a reached vertex's state.
template<typename Store>
void grow(const Points& positions, const SparseRows& oneRings, std::size_t source, double radius, Store& store,
  std::vector<std::pair<double, std::int32_t>>& front, std::vector<BallVertex>& ball)
{
  using Entry = std::pair<double, std::int32_t>;
  const auto later = std::greater<Entry>();
  front.clear();
  ball.clear();
  store.reach(static_cast<std::int32_t>(source), 0.0);
  front.emplace_back(0.0, static_cast<std::int32_t>(source));
  while (!front.empty())
  {
    std::pop_heap(front.begin(), front.end(), later);
    const auto [distance, v] = front.back();
    front.pop_back();
    Reached& state = store.state(v);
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
      const auto [reached, isNew] = store.reach(u, through);
      if (isNew || (!reached.settled && through < reached.distance))
      {
        reached.distance = through;
        front.emplace_back(through, u);
        std::push_heap(front.begin(), front.end(), later);
      }
    }
  }
}

/// Only the vertices reached so far are stored: a small ball costs its own size, not the mesh's.
struct SparseStore
{
  std::unordered_map<std::int32_t, Reached> reached;

  std::pair<Reached&, bool> reach(std::int32_t u, double distance)
  {
    const auto [it, isNew] = this->reached.try_emplace(u, Reached{ distance, false });
    return { it->second, isNew };
  }
  Reached& state(std::int32_t v) { return this->reached[v]; }
};
} // namespace

/// One entry per vertex, valid where its stamp is the current ball's.
struct GeodesicBalls::DenseStore
{
  std::vector<Reached> reached;
  std::vector<std::uint32_t> stamp;
  std::uint32_t current = 0;

  std::pair<Reached&, bool> reach(std::int32_t u, double distance)
  {
    const bool isNew = this->stamp[u] != this->current;
    if (isNew)
    {
      this->stamp[u] = this->current;
      this->reached[u] = { distance, false };
    }
    return { this->reached[u], isNew };
  }
  Reached& state(std::int32_t v) { return this->reached[v]; }
};

std::vector<BallVertex> geodesicBall(
  const Points& positions, const SparseRows& oneRings, std::size_t source, double radius)
{
  checkMesh(positions, oneRings);
  checkBall(static_cast<std::size_t>(positions.rows()), source, radius);
  SparseStore store;
  std::vector<std::pair<double, std::int32_t>> front;
  std::vector<BallVertex> ball;
  grow(positions, oneRings, source, radius, store, front, ball);
  return ball;
}

GeodesicBalls::GeodesicBalls(const Points& positions, const SparseRows& oneRings)
  : Positions(positions)
  , OneRings(oneRings)
  , Store(new DenseStore)
{
  checkMesh(positions, oneRings);
  this->Store->reached.resize(static_cast<std::size_t>(positions.rows()));
  this->Store->stamp.assign(static_cast<std::size_t>(positions.rows()), 0);
}

GeodesicBalls::~GeodesicBalls() = default;

const std::vector<BallVertex>& GeodesicBalls::ball(std::size_t source, double radius)
{
  checkBall(this->Store->stamp.size(), source, radius);
  if (++this->Store->current == 0) // the stamps wrapped around: clear them once every 2^32 balls
  {
    std::fill(this->Store->stamp.begin(), this->Store->stamp.end(), 0);
    this->Store->current = 1;
  }
  grow(this->Positions, this->OneRings, source, radius, *this->Store, this->Front, this->Ball);
  return this->Ball;
}

} // namespace lps
