#include "RayVisibility.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace lps
{
namespace
{
constexpr double SegmentEpsilon = 1e-7;
constexpr std::int32_t LeafSize = 4;
constexpr int Bins = 16;         // surface-area-heuristic candidate splits per node, along its longest centroid axis
constexpr int MaximumDepth = 60; // a deeper node is a leaf whatever its size: the walk's stack stays small
// Barycentric slack: a ray exactly through an edge or a corner of two triangles must not slip between them
// (measured: the eye on the z axis of an icosphere saw 4 back vertices through front vertices without it).
constexpr double EdgeSlack = 1e-9;

/// Möller–Trumbore (triangles grown by EdgeSlack in barycentric terms): the ray parameter t of the hit of
/// origin + t·direction with the triangle of corner a and edges e1 = b − a, e2 = c − a, or a negative number when
/// there is none (parallel rays included).
double hitParameter(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& a,
  const Eigen::Vector3d& e1, const Eigen::Vector3d& e2)
{
  const Eigen::Vector3d p = direction.cross(e2);
  const double det = e1.dot(p);
  if (det == 0.0)
  {
    return -1.0;
  }
  const double inverse = 1.0 / det;
  const Eigen::Vector3d s = origin - a;
  const double u = s.dot(p) * inverse;
  if (u < -EdgeSlack || u > 1.0 + EdgeSlack)
  {
    return -1.0;
  }
  const Eigen::Vector3d q = s.cross(e1);
  const double v = direction.dot(q) * inverse;
  if (v < -EdgeSlack || u + v > 1.0 + EdgeSlack)
  {
    return -1.0;
  }
  return e2.dot(q) * inverse;
}

/// Slab test of the segment origin + t·direction, t in [0, tMax], against the box.
bool meetsBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& inverseDirection, double tMax,
  const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  double t0 = 0.0, t1 = tMax;
  for (int k = 0; k < 3; ++k)
  {
    double near = (lo[k] - origin[k]) * inverseDirection[k];
    double far = (hi[k] - origin[k]) * inverseDirection[k];
    if (near > far)
    {
      std::swap(near, far);
    }
    if (std::isnan(near) || std::isnan(far))
    {
      continue; // 0·∞: the segment lies in the slab's boundary plane; keep the box
    }
    t0 = std::max(t0, near);
    t1 = std::min(t1, far);
    if (t0 > t1)
    {
      return false;
    }
  }
  return true;
}

double halfArea(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  const Eigen::Vector3d e = (hi - lo).cwiseMax(0.0);
  return e[0] * e[1] + e[1] * e[2] + e[2] * e[0];
}
} // namespace

struct RayVisibility::BuildState
{
  std::vector<std::int32_t> order;               ///< triangle indices, permuted so that each node's are contiguous
  std::vector<Eigen::Vector3d> lo, hi, centroid; ///< per triangle
};

RayVisibility::RayVisibility(const Points& positions, const Triangles& triangles)
  : Positions(positions)
  , Faces(triangles)
{
  if (triangles.size() > 0 &&
    (triangles.minCoeff() < 0 || triangles.maxCoeff() >= static_cast<std::int64_t>(positions.rows())))
  {
    throw std::invalid_argument("a triangle corner is not a point of the mesh");
  }
  const std::size_t f = static_cast<std::size_t>(triangles.rows());
  this->OnSurface.assign(static_cast<std::size_t>(positions.rows()), 0);
  BuildState state;
  state.order.resize(f);
  std::iota(state.order.begin(), state.order.end(), 0);
  state.lo.resize(f);
  state.hi.resize(f);
  state.centroid.resize(f);
  for (std::size_t t = 0; t < f; ++t)
  {
    const Eigen::Index row = static_cast<Eigen::Index>(t);
    const Eigen::Vector3d a = positions.row(triangles(row, 0)).transpose();
    const Eigen::Vector3d b = positions.row(triangles(row, 1)).transpose();
    const Eigen::Vector3d c = positions.row(triangles(row, 2)).transpose();
    state.lo[t] = a.cwiseMin(b).cwiseMin(c);
    state.hi[t] = a.cwiseMax(b).cwiseMax(c);
    state.centroid[t] = (a + b + c) / 3.0;
    for (int k = 0; k < 3; ++k)
    {
      this->OnSurface[static_cast<std::size_t>(triangles(row, k))] = 1;
    }
  }
  if (f > 0)
  {
    this->Leaves.reserve(f);
    this->Nodes.reserve(2 * f / LeafSize + 2);
    this->build(state, 0, static_cast<std::int32_t>(f), 0);
  }
}

std::int32_t RayVisibility::build(BuildState& state, std::int32_t first, std::int32_t count, int depth)
{
  Node node;
  node.lo.setConstant(std::numeric_limits<double>::infinity());
  node.hi.setConstant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d centroidLo = node.lo, centroidHi = node.hi;
  for (std::int32_t i = first; i < first + count; ++i)
  {
    const std::size_t t = static_cast<std::size_t>(state.order[static_cast<std::size_t>(i)]);
    node.lo = node.lo.cwiseMin(state.lo[t]);
    node.hi = node.hi.cwiseMax(state.hi[t]);
    centroidLo = centroidLo.cwiseMin(state.centroid[t]);
    centroidHi = centroidHi.cwiseMax(state.centroid[t]);
  }
  const std::int32_t index = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.push_back(node);
  Eigen::Index axis = 0;
  const double extent = (centroidHi - centroidLo).maxCoeff(&axis);
  if (count <= LeafSize || depth >= MaximumDepth || !(extent > 0.0))
  {
    this->Nodes[index].first = static_cast<std::int32_t>(this->Leaves.size());
    this->Nodes[index].count = count;
    for (std::int32_t i = first; i < first + count; ++i)
    {
      const std::int32_t t = state.order[static_cast<std::size_t>(i)];
      LeafTriangle leaf;
      leaf.a = this->Positions.row(this->Faces(t, 0)).transpose();
      leaf.ab = Eigen::Vector3d(this->Positions.row(this->Faces(t, 1)).transpose()) - leaf.a;
      leaf.ac = Eigen::Vector3d(this->Positions.row(this->Faces(t, 2)).transpose()) - leaf.a;
      for (int k = 0; k < 3; ++k)
      {
        leaf.corners[k] = this->Faces(t, k);
      }
      this->Leaves.push_back(leaf);
    }
    return index;
  }

  // Binned surface-area heuristic: the split of the centroids' bins that minimises Σ half-area × triangles of the
  // two sides, the expected work of a ray that meets this node (fewer boxes met than the median split's).
  const auto binOf = [&](std::int32_t t) {
    const double x = (state.centroid[static_cast<std::size_t>(t)][axis] - centroidLo[axis]) / extent;
    return std::min(Bins - 1, static_cast<int>(x * Bins));
  };
  std::array<Eigen::Vector3d, Bins> binLo, binHi;
  std::array<std::int32_t, Bins> binCount{};
  for (int b = 0; b < Bins; ++b)
  {
    binLo[b].setConstant(std::numeric_limits<double>::infinity());
    binHi[b].setConstant(-std::numeric_limits<double>::infinity());
  }
  for (std::int32_t i = first; i < first + count; ++i)
  {
    const std::int32_t t = state.order[static_cast<std::size_t>(i)];
    const int b = binOf(t);
    binLo[b] = binLo[b].cwiseMin(state.lo[static_cast<std::size_t>(t)]);
    binHi[b] = binHi[b].cwiseMax(state.hi[static_cast<std::size_t>(t)]);
    ++binCount[b];
  }
  std::array<double, Bins> rightCost{}; // rightCost[s]: bins [s, Bins) as one box
  Eigen::Vector3d lo = binLo[Bins - 1], hi = binHi[Bins - 1];
  std::int32_t right = 0;
  for (int s = Bins - 1; s > 0; --s)
  {
    lo = lo.cwiseMin(binLo[s]);
    hi = hi.cwiseMax(binHi[s]);
    right += binCount[s];
    rightCost[s] = right > 0 ? halfArea(lo, hi) * right : 0.0;
  }
  lo = binLo[0];
  hi = binHi[0];
  std::int32_t left = 0;
  int split = 1;
  double best = std::numeric_limits<double>::infinity();
  for (int s = 1; s < Bins; ++s)
  {
    lo = lo.cwiseMin(binLo[s - 1]);
    hi = hi.cwiseMax(binHi[s - 1]);
    left += binCount[s - 1];
    const double cost = (left > 0 ? halfArea(lo, hi) * left : 0.0) + rightCost[s];
    if (left > 0 && left < count && cost < best)
    {
      best = cost;
      split = s;
    }
  }
  const auto middle = std::stable_partition(
    state.order.begin() + first, state.order.begin() + first + count, [&](std::int32_t t) { return binOf(t) < split; });
  const std::int32_t half = static_cast<std::int32_t>(middle - (state.order.begin() + first));
  const std::int32_t leftChild = this->build(state, first, half, depth + 1);
  const std::int32_t rightChild = this->build(state, first + half, count - half, depth + 1);
  this->Nodes[index].left = leftChild;
  this->Nodes[index].right = rightChild;
  this->Nodes[index].axis = static_cast<int>(axis);
  return index;
}

bool RayVisibility::occluded(const Eigen::Vector3d& eye, std::int32_t vertex) const
{
  return this->occluded(eye, this->Positions.row(vertex).transpose(), vertex);
}

bool RayVisibility::occluded(
  const Eigen::Vector3d& eye, const Eigen::Vector3d& target, std::int32_t skippedCorner) const
{
  if (this->Nodes.empty())
  {
    return false;
  }
  const Eigen::Vector3d direction = target - eye;
  const Eigen::Vector3d inverse = direction.cwiseInverse();
  const double tMax = 1.0 - SegmentEpsilon;
  constexpr int StackSize = 2 * MaximumDepth + 8;
  std::int32_t stack[StackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = this->Nodes[static_cast<std::size_t>(stack[--top])];
    if (!meetsBox(eye, inverse, tMax, node.lo, node.hi))
    {
      continue;
    }
    if (node.count > 0)
    {
      for (std::int32_t i = node.first; i < node.first + node.count; ++i)
      {
        const LeafTriangle& t = this->Leaves[static_cast<std::size_t>(i)];
        if (t.corners[0] == skippedCorner || t.corners[1] == skippedCorner || t.corners[2] == skippedCorner)
        {
          continue;
        }
        const double hit = hitParameter(eye, direction, t.a, t.ab, t.ac);
        if (hit > 0.0 && hit < tMax)
        {
          return true;
        }
      }
    }
    else
    {
      // The child on the eye's side first: an occluder near the eye ends the walk sooner. The order changes the
      // work, never the answer.
      const bool leftFirst = direction[node.axis] >= 0.0;
      stack[top++] = leftFirst ? node.right : node.left;
      stack[top++] = leftFirst ? node.left : node.right;
    }
  }
  return false;
}

std::vector<unsigned char> RayVisibility::visibleFrom(const Eigen::Vector3d& eye, const ParallelFor& parallelFor) const
{
  std::vector<unsigned char> visible(static_cast<std::size_t>(this->Positions.rows()), 0);
  parallelFor(visible.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      visible[v] = this->OnSurface[v] && !this->occluded(eye, static_cast<std::int32_t>(v)) ? 1 : 0;
    }
  });
  return visible;
}

} // namespace lps
