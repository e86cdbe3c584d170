// Meshes made in-process for the benchmark: geodesic spheres of any size, with bumps so that the signature varies.
#pragma once

#include "Types.h"

namespace lps
{
namespace bench
{

struct GeneratedMesh
{
  Points positions;
  Triangles triangles;
};

/// Icosahedron with every face split into frequency² triangles (10·f² + 2 vertices), projected onto the unit
/// sphere and displaced radially by 1 + 0.05·sin(6x)·sin(6y)·sin(6z).
GeneratedMesh bumpyGeodesicSphere(int frequency);

/// The frequency whose sphere has the vertex count closest to `vertices`.
int frequencyForVertexCount(std::size_t vertices);

} // namespace bench
} // namespace lps
