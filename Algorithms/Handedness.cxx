#include "Handedness.h"

#include "CotangentLaplacian.h"

#include <algorithm>
#include <stdexcept>

namespace lps
{

Eigen::VectorXd handedness(
  const Points& positions, const Triangles& triangles, const Eigen::VectorXd& f, const Eigen::VectorXd& g)
{
  const Eigen::Index n = positions.rows();
  if (f.size() != n || g.size() != n)
  {
    throw std::invalid_argument("handedness needs one value of each field per vertex");
  }
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), area = Eigen::VectorXd::Zero(n);
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    const int corner[3] = { triangles(t, 0), triangles(t, 1), triangles(t, 2) };
    const Eigen::Vector3d p[3] = { positions.row(corner[0]).transpose(), positions.row(corner[1]).transpose(),
      positions.row(corner[2]).transpose() };
    const Eigen::Vector3d normal = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twiceArea = normal.norm();
    const double longest2 =
      std::max({ (p[1] - p[0]).squaredNorm(), (p[2] - p[1]).squaredNorm(), (p[0] - p[2]).squaredNorm() });
    if (!(twiceArea > DegenerateTriangleTolerance * longest2))
    {
      continue;
    }
    const Eigen::Vector3d unit = normal / twiceArea;
    // ∇u = Σ_c u_c (n × e_c) / (2A), e_c the edge opposite corner c, running with the triangle's orientation.
    Eigen::Vector3d gradientF = Eigen::Vector3d::Zero(), gradientG = Eigen::Vector3d::Zero();
    for (int c = 0; c < 3; ++c)
    {
      const Eigen::Vector3d across = unit.cross(p[(c + 2) % 3] - p[(c + 1) % 3]);
      gradientF += f[corner[c]] * across;
      gradientG += g[corner[c]] * across;
    }
    const double chi = unit.dot(gradientF.cross(gradientG)) / (twiceArea * twiceArea);
    const double triangleArea = 0.5 * twiceArea;
    for (int c = 0; c < 3; ++c)
    {
      sum[corner[c]] += triangleArea * chi;
      area[corner[c]] += triangleArea;
    }
  }
  for (Eigen::Index i = 0; i < n; ++i)
  {
    sum[i] = area[i] > 0.0 ? sum[i] / area[i] : 0.0;
  }
  return sum;
}

} // namespace lps
