#include "RayVisibility.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lps
{
namespace
{
constexpr double SegmentEpsilon = 1e-7;
constexpr std::int32_t LeafSize = 4;
// Barycentric slack: a ray exactly through an edge or a corner of two triangles must not slip between them
// (measured: the eye on the z axis of an icosphere saw 4 back vertices through front vertices without it).
constexpr double EdgeSlack = 1e-9;

/// Möller–Trumbore (triangles grown by EdgeSlack in barycentric terms): the ray parameter t of the hit of origin + t·direction with triangle (a, b, c), or a negative
/// number when there is none (parallel rays included).
double hitParameter(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, const Eigen::Vector3d& a,
  const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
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
} // namespace

RayVisibility::RayVisibility(const Points& positions, const Triangles& triangles)
  : Positions(positions)
  , Faces(triangles)
{
  if (triangles.size() > 0 &&
    (triangles.minCoeff() < 0 || triangles.maxCoeff() >= static_cast<std::int64_t>(positions.rows())))
  {
    throw std::invalid_argument("a triangle corner is not a point of the mesh");
  }
  this->Order.resize(static_cast<std::size_t>(triangles.rows()));
  std::iota(this->Order.begin(), this->Order.end(), 0);
  if (!this->Order.empty())
  {
    this->Nodes.reserve(2 * this->Order.size() / LeafSize + 2);
    this->build(0, static_cast<std::int32_t>(this->Order.size()), 0);
  }
}

std::int32_t RayVisibility::build(std::int32_t first, std::int32_t count, int depth)
{
  Node node;
  node.lo.setConstant(std::numeric_limits<double>::infinity());
  node.hi.setConstant(-std::numeric_limits<double>::infinity());
  Eigen::Vector3d centroidLo = node.lo, centroidHi = node.hi;
  for (std::int32_t i = first; i < first + count; ++i)
  {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d p = this->Positions.row(this->Faces(this->Order[i], k)).transpose();
      node.lo = node.lo.cwiseMin(p);
      node.hi = node.hi.cwiseMax(p);
      centroid += p / 3.0;
    }
    centroidLo = centroidLo.cwiseMin(centroid);
    centroidHi = centroidHi.cwiseMax(centroid);
  }
  const std::int32_t index = static_cast<std::int32_t>(this->Nodes.size());
  this->Nodes.push_back(node);
  if (count <= LeafSize || depth > 60)
  {
    this->Nodes[index].first = first;
    this->Nodes[index].count = count;
    return index;
  }
  Eigen::Index axis = 0;
  (centroidHi - centroidLo).maxCoeff(&axis);
  const auto centroid = [&](std::int32_t t) {
    return this->Positions(this->Faces(t, 0), axis) + this->Positions(this->Faces(t, 1), axis) +
      this->Positions(this->Faces(t, 2), axis);
  };
  const std::int32_t half = count / 2;
  std::nth_element(this->Order.begin() + first, this->Order.begin() + first + half,
    this->Order.begin() + first + count, [&](std::int32_t a, std::int32_t b) { return centroid(a) < centroid(b); });
  const std::int32_t left = this->build(first, half, depth + 1);
  const std::int32_t right = this->build(first + half, count - half, depth + 1);
  this->Nodes[index].left = left;
  this->Nodes[index].right = right;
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
  std::int32_t stack[128];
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
        const std::int32_t t = this->Order[static_cast<std::size_t>(i)];
        if (this->Faces(t, 0) == skippedCorner || this->Faces(t, 1) == skippedCorner ||
          this->Faces(t, 2) == skippedCorner)
        {
          continue;
        }
        const double hit = hitParameter(eye, direction, this->Positions.row(this->Faces(t, 0)).transpose(),
          this->Positions.row(this->Faces(t, 1)).transpose(), this->Positions.row(this->Faces(t, 2)).transpose());
        if (hit > 0.0 && hit < tMax)
        {
          return true;
        }
      }
    }
    else if (top + 2 <= 128)
    {
      stack[top++] = node.left;
      stack[top++] = node.right;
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
      visible[v] = this->occluded(eye, static_cast<std::int32_t>(v)) ? 0 : 1;
    }
  });
  return visible;
}

} // namespace lps
