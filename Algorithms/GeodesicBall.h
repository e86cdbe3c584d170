// The geodesic ball of a vertex: every vertex within a distance of it along mesh edges (Dijkstra's algorithm stopped
// at the radius). Edge paths overestimate the surface geodesic by a few percent on a regular triangulation; that is
// accurate enough to leave a source's own neighbourhood out of same-mesh matching.
#pragma once

#include "Types.h"

#include <memory>
#include <utility>

namespace lps
{

/// A vertex of a geodesic ball with its edge-path distance from the ball's centre.
struct BallVertex
{
  std::int32_t vertex;
  double distance;
};

/// The vertices whose shortest edge path from `source` is at most `radius` long.
/// Inputs:  positions  n×3 vertex positions (finite; edge lengths are measured on them)
///          oneRings   n value-less sparse rows, row v = the 1-ring of v (buildOneRings of MeshTopology.h)
///          source     the centre, in [0, n)
///          radius     ≥ 0, in the units of positions; +∞ gives the source's whole connected component
/// Output:  the ball in the order Dijkstra settles it (non-decreasing distance), the source first at distance 0.
///          Radius 0 still reaches vertices at distance 0 (coincident vertices joined by an edge); an isolated
///          source gives itself alone.
/// Throws std::invalid_argument when source is out of range, radius is negative or NaN, or oneRings does not have
/// one row per position.
std::vector<BallVertex> geodesicBall(
  const Points& positions, const SparseRows& oneRings, std::size_t source, double radius);

/// Many balls on one mesh, each exactly geodesicBall's, from a workspace of one entry per vertex allocated once:
/// for callers that grow thousands of small balls (the coarse context's seeds), where geodesicBall's per-ball hash
/// map would cost more than the search.
class GeodesicBalls
{
public:
  /// positions and oneRings as geodesicBall's, kept by reference: they must outlive this object.
  /// Throws std::invalid_argument when oneRings does not have one row per position.
  GeodesicBalls(const Points& positions, const SparseRows& oneRings);
  ~GeodesicBalls();
  GeodesicBalls(const GeodesicBalls&) = delete;
  GeodesicBalls& operator=(const GeodesicBalls&) = delete;

  /// geodesicBall(positions, oneRings, source, radius), valid until the next call; throws as it does.
  const std::vector<BallVertex>& ball(std::size_t source, double radius);

private:
  struct DenseStore;
  const Points& Positions;
  const SparseRows& OneRings;
  std::unique_ptr<DenseStore> Store;
  std::vector<std::pair<double, std::int32_t>> Front;
  std::vector<BallVertex> Ball;
};

} // namespace lps
