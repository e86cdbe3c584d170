// A mesh cut into pieces of triangles as a partitioner (D3) cuts it, for the distributed algorithms' tests: each
// piece numbers its own points, and points on a cut are on several pieces.
#pragma once

#include "SyntheticMeshes.h"

#include <array>
#include <cstdint>
#include <vector>

namespace lps
{
namespace test
{

/// A partitioner's piece: its triangles, its own points (in a shuffled order), their global indices.
struct TrianglePiece
{
  Points positions;
  Triangles triangles;
  std::vector<std::int64_t> ids;
};

/// The triangles cut into `count` pieces by the angle of their centroid around z; seed shuffles each piece's points.
std::vector<TrianglePiece> cutByTriangles(const Mesh& mesh, int count, unsigned seed);

std::array<std::int64_t, 3> sortedCorners(std::array<std::int64_t, 3> corners);

} // namespace test
} // namespace lps
