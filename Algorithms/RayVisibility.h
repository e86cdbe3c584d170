// Exact ray-cast visibility: the reference that the rendered (ID-buffer) visibility of best-view
// selection is measured against, and the best-view filter's exact visibility rule (vtkBestViewSelector's
// VISIBILITY_RAY_CAST, chosen automatically on coarse meshes).
//
//   v is visible from the eye e when v is a corner of some triangle and no triangle that does not have v as a
//   corner meets the segment e→v at a parameter t < 1 − ε (t = 0 at the eye, 1 at v; ε = 1e-7, relative to the
//   segment's length).
//
// Triangles incident to v are skipped, since they all touch the segment at v itself; the intersection test
// (Möller–Trumbore) grows each triangle by 1e-9 in barycentric terms, so that a ray exactly through a shared edge
// or corner counts as a hit (without it, rays through front vertices of an icosphere slipped through). A vertex of
// no triangle is on no surface: it is never visible (the ID buffer does not draw it either). Points outside the
// view cone are not culled (the camera model keeps the whole mesh in view).
//
// The answer is a yes/no over all triangles, so it does not depend on how the hierarchy below is built or walked:
// any hierarchy gives the brute-force loop's answer, bit for bit.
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
  /// Builds the hierarchy (binned surface-area-heuristic splits; 4 triangles a leaf at most, unless their centroids
  /// coincide or the depth reaches 60). Throws std::invalid_argument for a corner index outside the points.
  RayVisibility(const Points& positions, const Triangles& triangles);

  /// visible[v] = 1 when vertex v is visible from eye (rule above), else 0. Runs vertices through parallelFor.
  std::vector<unsigned char> visibleFrom(const Eigen::Vector3d& eye, const ParallelFor& parallelFor = serialFor) const;

  /// True when some triangle without `vertex` as a corner meets the segment from eye to the vertex before it.
  bool occluded(const Eigen::Vector3d& eye, std::int32_t vertex) const;

  /// The same test for any target point: true when some triangle without skippedCorner as a corner (−1: none is
  /// skipped) meets the segment from eye to target before it. For a mesh split over processes: the target is a
  /// vertex that may live elsewhere, and each process tests its own triangles.
  bool occluded(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, std::int32_t skippedCorner) const;

  /// True when vertex is a corner of some triangle (a vertex of no triangle is never visible).
  Eigen::Vector3d position(std::int32_t vertex) const { return this->Positions.row(vertex).transpose(); }
  bool onSurface(std::int32_t vertex) const { return this->OnSurface[static_cast<std::size_t>(vertex)] != 0; }

private:
  struct Node
  {
    Eigen::Vector3d lo, hi;
    std::int32_t first = 0, count = 0; ///< leaf: Leaves[first, first+count); inner: count = 0
    std::int32_t left = -1, right = -1;
    int axis = 0; ///< inner: the split axis (left holds the smaller centroids), to walk the eye's side first
  };

  /// A triangle as the intersection test reads it, stored in leaf order so that a leaf is one contiguous block.
  struct LeafTriangle
  {
    Eigen::Vector3d a, ab, ac; ///< corner a and the edges b − a, c − a
    std::int32_t corners[3];
  };

  struct BuildState; ///< the triangles' boxes and centroids, while building
  std::int32_t build(BuildState& state, std::int32_t first, std::int32_t count, int depth);

  Points Positions; // copies: the hierarchy stays valid whatever happens to the caller's mesh
  Triangles Faces;
  std::vector<unsigned char> OnSurface;
  std::vector<LeafTriangle> Leaves;
  std::vector<Node> Nodes;
};

} // namespace lps
