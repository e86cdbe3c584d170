#include "ViewSphere.h"

#include "DistributedVisibility.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <utility>

namespace lps
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

double radians(double degrees)
{
  return degrees * Pi / 180.0;
}

/// Two unit tangents of the sphere at d, orthogonal to each other and to d.
std::pair<Eigen::Vector3d, Eigen::Vector3d> tangents(const Eigen::Vector3d& d)
{
  Eigen::Index least = 0;
  d.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d e1 = d.cross(Eigen::Vector3d::Unit(least)).normalized();
  return { e1, d.cross(e1) };
}

bool isIcosahedronSize(int count, int& levels)
{
  for (levels = 0; levels < 8; ++levels)
  {
    if (count == 10 * (1 << (2 * levels)) + 2)
    {
      return true;
    }
  }
  return false;
}
} // namespace

void subdividedIcosahedron(int levels, Points& positions, Triangles& triangles)
{
  if (levels < 0 || levels > 7)
  {
    throw std::invalid_argument("icosahedron subdivision levels must be in 0..7");
  }
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> p = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 }, { 0, -1, t }, { 0, 1, t },
    { 0, -1, -t }, { 0, 1, -t }, { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<int, 3>> f = { { 0, 11, 5 }, { 0, 5, 1 }, { 0, 1, 7 }, { 0, 7, 10 }, { 0, 10, 11 },
    { 1, 5, 9 }, { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 }, { 3, 9, 4 }, { 3, 4, 2 }, { 3, 2, 6 },
    { 3, 6, 8 }, { 3, 8, 9 }, { 4, 9, 5 }, { 2, 4, 11 }, { 6, 2, 10 }, { 8, 6, 7 }, { 9, 8, 1 } };
  for (auto& q : p)
  {
    q.normalize();
  }
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<int, int>, int> midpoint;
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = midpoint.find(key);
      if (it != midpoint.end())
      {
        return it->second;
      }
      p.push_back((p[a] + p[b]).normalized());
      const int index = static_cast<int>(p.size()) - 1;
      midpoint.emplace(key, index);
      return index;
    };
    std::vector<std::array<int, 3>> next;
    next.reserve(4 * f.size());
    for (const auto& tri : f)
    {
      const int ab = mid(tri[0], tri[1]), bc = mid(tri[1], tri[2]), ca = mid(tri[2], tri[0]);
      next.push_back({ tri[0], ab, ca });
      next.push_back({ tri[1], bc, ab });
      next.push_back({ tri[2], ca, bc });
      next.push_back({ ab, bc, ca });
    }
    f.swap(next);
  }
  positions.resize(static_cast<Eigen::Index>(p.size()), 3);
  for (std::size_t i = 0; i < p.size(); ++i)
  {
    positions.row(static_cast<Eigen::Index>(i)) = p[i].transpose();
  }
  triangles.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i)
  {
    triangles.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  }
}

std::vector<Eigen::Vector3d> icosahedronDirections(int levels)
{
  Points positions;
  Triangles triangles;
  subdividedIcosahedron(levels, positions, triangles);
  std::vector<Eigen::Vector3d> directions(static_cast<std::size_t>(positions.rows()));
  for (Eigen::Index i = 0; i < positions.rows(); ++i)
  {
    directions[static_cast<std::size_t>(i)] = positions.row(i).transpose();
  }
  return directions;
}

std::vector<Eigen::Vector3d> fibonacciDirections(int count)
{
  if (count < 1)
  {
    throw std::invalid_argument("the number of directions must be at least 1");
  }
  std::vector<Eigen::Vector3d> d(static_cast<std::size_t>(count));
  const double golden = Pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i)
  {
    const double z = 1.0 - (2.0 * i + 1.0) / count; // cell centres in z: no point exactly on a pole
    const double rho = std::sqrt(std::max(0.0, 1.0 - z * z));
    d[static_cast<std::size_t>(i)] = Eigen::Vector3d(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return d;
}

std::vector<Eigen::Vector3d> evenDirections(int count)
{
  int levels = 0;
  return isIcosahedronSize(count, levels) ? icosahedronDirections(levels) : fibonacciDirections(count);
}

double CameraModel::distance() const
{
  return this->radius / std::sin(radians(this->viewAngleDegrees) / 2.0);
}

Eigen::Vector3d CameraModel::position(const Eigen::Vector3d& direction) const
{
  return this->centre + this->distance() * direction.normalized();
}

Eigen::Vector3d CameraModel::up(const Eigen::Vector3d& direction) const
{
  const Eigen::Vector3d d = direction.normalized();
  const double parallel = std::cos(radians(15.0));
  if (this->rollToReferenceUp && this->referenceUp.norm() > 0.0)
  {
    const Eigen::Vector3d reference = this->referenceUp.normalized();
    if (std::abs(reference.dot(d)) < parallel)
    {
      return (reference - reference.dot(d) * d).normalized();
    }
  }
  std::array<int, 3> order = { 0, 1, 2 };
  const Eigen::Vector3d alignment = (this->principalAxes.transpose() * this->referenceUp).cwiseAbs();
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return alignment[a] > alignment[b]; });
  for (int k : order)
  {
    Eigen::Vector3d axis = this->principalAxes.col(k).normalized();
    if (axis.dot(this->referenceUp) < 0.0)
    {
      axis = -axis;
    }
    if (std::abs(axis.dot(d)) < parallel)
    {
      return (axis - axis.dot(d) * d).normalized();
    }
  }
  return tangents(d).first; // unreachable for orthonormal axes: at most one is within 15° of d
}

BottomSupport bottomSupport(const Points& positions, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  BottomSupport support;
  const int axes[2] = { 1, 2 };
  for (int k = 0; k < 2; ++k)
  {
    const int a = axes[k], u = 0, v = a == 1 ? 2 : 1; // the other two coordinates
    const double top = lo[a] + 0.03 * (hi[a] - lo[a]);
    double* r = support.rectangle[k];
    for (Eigen::Index i = 0; i < positions.rows(); ++i)
    {
      if (positions(i, a) <= top)
      {
        r[0] = std::min(r[0], positions(i, u));
        r[1] = std::max(r[1], positions(i, u));
        r[2] = std::min(r[2], positions(i, v));
        r[3] = std::max(r[3], positions(i, v));
      }
    }
  }
  return support;
}

BottomSupport combined(const BottomSupport& a, const BottomSupport& b)
{
  BottomSupport c;
  for (int k = 0; k < 2; ++k)
  {
    c.rectangle[k][0] = std::min(a.rectangle[k][0], b.rectangle[k][0]);
    c.rectangle[k][1] = std::max(a.rectangle[k][1], b.rectangle[k][1]);
    c.rectangle[k][2] = std::min(a.rectangle[k][2], b.rectangle[k][2]);
    c.rectangle[k][3] = std::max(a.rectangle[k][3], b.rectangle[k][3]);
  }
  return c;
}

Eigen::Vector3d automaticUp(const BottomSupport& support, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  const Eigen::Vector3d extent = hi - lo;
  double share[2];
  for (int k = 0; k < 2; ++k)
  {
    const double* r = support.rectangle[k];
    const int u = 0, v = k == 0 ? 2 : 1;
    const double section = extent[u] * extent[v];
    const double base = std::max(0.0, r[1] - r[0]) * std::max(0.0, r[3] - r[2]);
    share[k] = section > 0.0 ? base / section : 0.0;
  }
  return share[1] > 1.5 * share[0] ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitY();
}

Eigen::Vector3d automaticUp(const Points& positions)
{
  if (positions.rows() == 0)
  {
    throw std::invalid_argument("the automatic up needs at least one point");
  }
  const Eigen::Vector3d lo = positions.colwise().minCoeff().transpose(),
                        hi = positions.colwise().maxCoeff().transpose();
  return automaticUp(bottomSupport(positions, lo, hi), lo, hi);
}

CameraModel cameraModelOf(const Points& positions, double viewAngleDegrees, const Eigen::Vector3d& referenceUp)
{
  if (positions.rows() == 0)
  {
    throw std::invalid_argument("the camera model needs at least one point");
  }
  if (!(viewAngleDegrees > 0.0 && viewAngleDegrees < 180.0))
  {
    throw std::invalid_argument("the view angle must be in (0, 180) degrees");
  }
  CameraModel model;
  const Eigen::RowVector3d lo = positions.colwise().minCoeff(), hi = positions.colwise().maxCoeff();
  model.centre = (0.5 * (lo + hi)).transpose();
  model.radius = 0.5 * (hi - lo).norm();
  if (!(model.radius > 0.0))
  {
    model.radius = 0.5; // a single point: VTK's ResetCamera also falls back to a unit box
  }
  model.viewAngleDegrees = viewAngleDegrees;
  model.referenceUp = referenceUp.norm() > 0.0 ? referenceUp.normalized() : Eigen::Vector3d::UnitY();
  const Eigen::RowVector3d mean = positions.colwise().mean();
  const Eigen::MatrixXd centred = positions.rowwise() - mean;
  const Eigen::Matrix3d covariance = centred.transpose() * centred;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  model.principalAxes = eigen.eigenvectors();
  return model;
}

std::vector<double> rankSum(const double* values, std::size_t n, int m)
{
  return distributedRankSum(SingleProcess(), values, n, m);
}

ViewSearchResult searchBestView(
  const ViewScore& score, const ViewSearchOptions& options, const ProgressCallback& progress)
{
  if (options.candidates < 1 || options.exhaustiveViews < 1 || options.refineFrom < 0 ||
    !(options.toleranceDegrees > 0.0))
  {
    throw std::invalid_argument("view search: candidates, exhaustive views ≥ 1, refineFrom ≥ 0, tolerance > 0");
  }
  ViewSearchResult result;
  const bool fromAbove = options.above.squaredNorm() > 0.0;
  const auto evaluate = [&](const Eigen::Vector3d& d, bool candidate, double fraction) {
    if (fromAbove && d.dot(options.above) < 0.0)
    {
      return -std::numeric_limits<double>::infinity(); // below: never the best, never a refinement step
    }
    EvaluatedView view{ d.normalized(), score(d.normalized()), candidate };
    result.views.push_back(view);
    if (result.views.size() == 1 || view.score > result.bestScore)
    {
      result.bestScore = view.score;
      result.bestDirection = view.direction;
    }
    if (progress && !progress(std::min(fraction, 1.0)))
    {
      throw Cancelled();
    }
    return view.score;
  };

  const int count = options.exhaustive ? options.exhaustiveViews : options.candidates;
  std::vector<Eigen::Vector3d> start = evenDirections(count);
  if (!options.exhaustive)
  {
    for (const Eigen::Vector3d& seed : options.seeds)
    {
      if (seed.allFinite() && seed.norm() > 0.0)
      {
        start.push_back(seed);
      }
    }
  }
  // Progress: the candidates take the first 40 % (all of it when exhaustive); refinement is open-ended.
  const double candidateShare = options.exhaustive || options.refineFrom == 0 ? 1.0 : 0.4;
  for (std::size_t i = 0; i < start.size(); ++i)
  {
    evaluate(start[i], true, candidateShare * static_cast<double>(i + 1) / start.size());
  }
  const std::size_t scored = result.views.size(); // the candidates scored (all, unless some were below)
  if (options.exhaustive || options.refineFrom == 0 || scored == 0)
  {
    return result;
  }

  const double spacing = std::sqrt(4.0 * Pi / static_cast<double>(count)); // mean spacing of the candidates, radians
  // The starts: the best candidates that are local maxima of the candidate set (no better candidate within 1.5
  // spacings), so that the climbs explore different hills rather than three sides of one; then the best others.
  std::vector<std::size_t> order(scored);
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return result.views[a].score > result.views[b].score; });
  const double neighbourhood = std::cos(std::min(Pi, 1.5 * spacing));
  std::vector<std::size_t> best, others;
  for (std::size_t i : order)
  {
    bool localMaximum = true;
    for (std::size_t j = 0; j < scored && localMaximum; ++j)
    {
      localMaximum = j == i || result.views[j].direction.dot(result.views[i].direction) < neighbourhood ||
        result.views[j].score <= result.views[i].score;
    }
    (localMaximum ? best : others).push_back(i);
  }
  best.insert(best.end(), others.begin(), others.end());
  best.resize(std::min<std::size_t>(best.size(), static_cast<std::size_t>(options.refineFrom)));

  const double tolerance = radians(options.toleranceDegrees);
  const double firstStep = std::min(0.5 * spacing, Pi / 4.0);
  const double halvings = std::max(1.0, std::ceil(std::log2(firstStep / tolerance)) + 1.0);
  for (std::size_t s = 0; s < best.size(); ++s)
  {
    Eigen::Vector3d current = result.views[best[s]].direction;
    double currentScore = result.views[best[s]].score;
    int halved = 0;
    int moved = 0; // a guard: a strictly increasing climb at a fixed step ends, but never let it wander long
    for (double step = firstStep; step >= tolerance && moved < 200;)
    {
      const auto [e1, e2] = tangents(current);
      const std::array<Eigen::Vector3d, 4> moves = { e1, -e1, e2, -e2 };
      Eigen::Vector3d next = current;
      double nextScore = currentScore;
      for (const Eigen::Vector3d& e : moves)
      {
        const Eigen::Vector3d d = std::cos(step) * current + std::sin(step) * e;
        const double fraction =
          candidateShare + (1.0 - candidateShare) * (s + std::min(1.0, halved / halvings)) / best.size();
        const double value = evaluate(d, false, fraction);
        if (value > nextScore)
        {
          next = d.normalized();
          nextScore = value;
        }
      }
      if (nextScore > currentScore)
      {
        current = next;
        currentScore = nextScore;
        ++moved;
      }
      else
      {
        step *= 0.5;
        ++halved;
      }
    }
  }
  return result;
}

} // namespace lps
