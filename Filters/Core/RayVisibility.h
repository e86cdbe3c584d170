// Exact ray-cast visibility (issue 6): the reference that the rendered (ID-buffer) visibility of best-view
// selection is measured against.
//
//   v is visible from the eye e when no triangle that does not have v as a corner meets the segment e→v at a
//   parameter t < 1 − ε (t = 0 at the eye, 1 at v; ε = 1e-7, relative to the segment's length).
//
// Triangles incident to v are skipped, since they all touch the segment at v itself; the intersection test
// (Möller–Trumbore) grows each triangle by 1e-9 in barycentric terms, so that a ray exactly through a shared edge
// or corner counts as a hit (without it, rays through front vertices of an icosphere slipped through). Points outside the view cone are not culled (the camera model keeps the whole mesh in view).
#pragma once

#include "Types.h"

#include <Eigen/Core>

#include <vector>

namespace lps
{

/// A bounding-volume hierarchy over the triangles, built once, queried for many eyes.
class RayVisibility
{
public:
  /// Builds the hierarchy (median splits, 4 triangles a leaf). Throws std::invalid_argument for a corner index
  /// outside the points.
  RayVisibility(const Points& positions, const Triangles& triangles);

  /// visible[v] = 1 when vertex v is visible from eye (rule above), else 0. Runs vertices through parallelFor.
  std::vector<unsigned char> visibleFrom(
    const Eigen::Vector3d& eye, const ParallelFor& parallelFor = serialFor) const;

  /// True when some triangle without `vertex` as a corner meets the segment from eye to the vertex before it.
  bool occluded(const Eigen::Vector3d& eye, std::int32_t vertex) const;

  /// The same test for any target point: true when some triangle without skippedCorner as a corner (−1: none is
  /// skipped) meets the segment from eye to target before it. For a mesh split over processes: the target is a
  /// vertex that may live elsewhere, and each process tests its own triangles.
  bool occluded(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, std::int32_t skippedCorner) const;

private:
  struct Node
  {
    Eigen::Vector3d lo, hi;
    std::int32_t first = 0, count = 0; ///< leaf: triangles order[first, first+count); inner: count = 0
    std::int32_t left = -1, right = -1;
  };

  std::int32_t build(std::int32_t first, std::int32_t count, int depth);

  Points Positions; // copies: the hierarchy stays valid whatever happens to the caller's mesh
  Triangles Faces;
  std::vector<std::int32_t> Order;
  std::vector<Node> Nodes;
};

} // namespace lps
