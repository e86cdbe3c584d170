// Small meshes made in code for the core tests.
#pragma once

#include "Types.h"

#include <functional>

namespace lps
{
namespace test
{

struct Mesh
{
  Points positions;
  Triangles triangles;
};

/// Icosahedron subdivided `levels` times (1→4 midpoint split), projected onto the sphere of the given radius.
Mesh icosphere(int levels, double radius = 1.0);

/// Planar (z = 0) grid of (cells+1)² vertices over [0, cells]², two triangles per cell, each vertex jittered
/// in-plane by up to `jitter` (deterministic pseudo-random) except on the border.
Mesh planarGrid(int cells, double jitter = 0.0);

/// Closed surface of revolution about the x axis with nearly uniform edges of about `spacing`: rings every
/// `spacing` of arc length along the profile radius(x), x in [x0, x1] (radius 0 at both ends, one pole vertex
/// each), each ring with round(2π r / spacing) vertices, neighbouring rings zipped by angle.
Mesh surfaceOfRevolution(const std::function<double(double)>& radius, double x0, double x1, double spacing);

/// True for the border vertices of planarGrid(cells).
bool onGridBorder(int cells, std::size_t vertex);

} // namespace test
} // namespace lps
