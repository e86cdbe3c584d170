// Seed views of the best-view search: extra starting views guessed from the data.
//
// U(P) can peak in a needle a few degrees wide (the bundled teapot's inside bottom pole, seen only through its
// opening, scores 200 against 123–135 four degrees away), which no climb from 42 spread views finds. Such needles
// are made by the heaviest vertices, so the exact ray visibility (RayVisibility.h, no rendering) of the largest f
// is summed over the 2562 dense directions (icosahedronDirections(4)) and the best directions, at least 10° apart,
// are proposed; the view score (ID buffer or ray cast) then scores them like any candidate (ViewSphere.h).
#pragma once

#include "RayVisibility.h"
#include "Types.h"
#include "ViewSphere.h"

namespace lps
{

/// How many of the largest f the seed stage ray-casts on a mesh of `vertices` vertices: all of them when
/// `rayCastVisibility` and vertices ≤ 512, else 256.
/// Why all of them on small ray-cast meshes: the seed stage then scores the 2562 dense views exactly (what the
/// exhaustive search does), so the search never ends below the exhaustive reference. Measured on the armadillo
/// decimated to 501 vertices, f = rank sum, two broad peaks of U 1.6 % apart (front and back): the 256 largest rank
/// sums pointed the seeds at the lower one and the search ended at 0.988 of the exhaustive maximum, with all
/// vertices at 1.004. It costs 2562 rays a vertex, at most twice the 256-vertex stage (2 s at 501 vertices on 2
/// loaded cores).
std::size_t seedVertexCount(bool rayCastVisibility, std::int64_t vertices);

/// The `count` heaviest of the dense directions (weights[d]: Σ f of the heavy vertices seen from dense[d]), at least
/// 10° apart, heaviest first (ties: the lower index).
/// Throws std::invalid_argument when weights and dense differ in size.
std::vector<Eigen::Vector3d> seedsFromWeights(
  const std::vector<Eigen::Vector3d>& dense, const std::vector<double>& weights, std::size_t count);

/// The `heavyCount` vertices of largest f, largest first; ties: the smaller ids[v] (ids empty: the smaller index v).
std::vector<std::int32_t> heaviestVertices(
  const std::vector<double>& f, std::size_t heavyCount, const std::vector<std::int64_t>& ids = {});

/// A vertex whose rays the seed stage casts.
struct SeedTarget
{
  double value = 0.0; ///< its f
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  std::int32_t skippedCorner = -1; ///< the rays' vertex at it, whose triangles do not block its ray (−1: none)
  bool offSurface = false;         ///< a corner of no triangle: never seen
};

/// blocked[d × targets + t]: whether target t is hidden (or off the surface) from the eye of dense direction d.
std::vector<unsigned char> blockedSeedRays(const RayVisibility& rays, const CameraModel& model,
  const std::vector<Eigen::Vector3d>& dense, const std::vector<SeedTarget>& targets,
  const ParallelFor& parallel = serialFor);

/// seedsFromWeights with weights[d] = Σ value of the targets not blocked from dense[d].
std::vector<Eigen::Vector3d> seedsFromBlockedRays(const std::vector<Eigen::Vector3d>& dense,
  const std::vector<SeedTarget>& targets, const std::vector<unsigned char>& blocked, std::size_t count);

/// The seed views of a whole mesh: for each of the 2562 dense directions, Σ f over the heavy vertices that the exact
/// ray cast sees from there, then seedsFromWeights (blockedSeedRays, then seedsFromBlockedRays; a distributed run
/// ORs the blocked rays over the processes between the two: distributedHeavyVertexSeeds).
/// Inputs:  rays  the mesh's ray visibility; model  the camera model (eye position per direction); f  one value per
///          vertex; heavyCount  how many of the largest f take part; count  how many seeds (0: none)
std::vector<Eigen::Vector3d> heavyVertexSeeds(const RayVisibility& rays, const CameraModel& model,
  const std::vector<double>& f, std::size_t heavyCount, std::size_t count, const ParallelFor& parallel = serialFor);

} // namespace lps
