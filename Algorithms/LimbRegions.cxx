#include "LimbRegions.h"

#include "GeodesicBall.h"
#include "LaplaceBeltrami.h"
#include "MeshTopology.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace lps
{
namespace
{
constexpr double kUnreached = std::numeric_limits<double>::infinity();
constexpr int kLevels = 98; // interior levels of 100 evenly spaced ones from 0 to max d

/// Edge-path distances from source over its component (GeodesicBalls: Dijkstra over the one-rings). distance must
/// be kUnreached everywhere on entry except where reached is listed; on return reached lists exactly the vertices
/// with finite distance.
void shortestPaths(
  GeodesicBalls& balls, std::int32_t source, std::vector<double>& distance, std::vector<std::int32_t>& reached)
{
  for (const std::int32_t v : reached)
  {
    distance[v] = kUnreached;
  }
  reached.clear();
  for (const BallVertex& b : balls.ball(static_cast<std::size_t>(source), kUnreached))
  {
    distance[b.vertex] = b.distance;
    reached.push_back(b.vertex);
  }
}

/// The farthest of the listed vertices by key, ties to the smallest id.
std::int32_t farthest(const std::vector<std::int32_t>& vertices, const std::vector<double>& key)
{
  std::int32_t best = vertices.front();
  for (const std::int32_t v : vertices)
  {
    if (key[v] > key[best] || (key[v] == key[best] && v < best))
    {
      best = v;
    }
  }
  return best;
}

struct Tip
{
  double persistence;
  std::int32_t vertex;
};

/// The maxima of f over the component whose persistence (the drop from the maximum to the saddle where its branch
/// of the join tree meets a higher one; the component's highest point: the whole range) is at least persistence ·
/// range, each with that drop over the range (the join tree swept from the top, ties by id).
void persistentTips(const SparseRows& graph, const std::vector<std::int32_t>& component, const std::vector<double>& f,
  double persistence, std::vector<std::int32_t>& parent, std::vector<std::int32_t>& top, std::vector<Tip>& tips)
{
  std::vector<std::int32_t> order(component);
  std::sort(
    order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) { return f[a] != f[b] ? f[a] > f[b] : a < b; });
  const double range = f[order.front()] - f[order.back()];
  if (!(range > 0.0))
  {
    return;
  }
  const double least = persistence * range;
  const auto find = [&](std::int32_t x) {
    while (parent[x] != x)
    {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  tips.push_back({ 1.0, order.front() });
  std::vector<std::int32_t> roots;
  for (const std::int32_t v : order)
  {
    roots.clear();
    for (std::int64_t e = graph.rowStart[v]; e < graph.rowStart[v + 1]; ++e)
    {
      const std::int32_t w = graph.column[e];
      if (parent[w] >= 0)
      {
        roots.push_back(find(w));
      }
    }
    std::sort(roots.begin(), roots.end());
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    parent[v] = v;
    if (roots.empty())
    {
      top[v] = v;
      continue;
    }
    std::sort(roots.begin(), roots.end(),
      [&](std::int32_t a, std::int32_t b) { return f[top[a]] != f[top[b]] ? f[top[a]] > f[top[b]] : top[a] < top[b]; });
    const std::int32_t highest = roots.front();
    for (std::size_t k = 1; k < roots.size(); ++k)
    {
      const double drop = f[top[roots[k]]] - f[v]; // the lower branch ends here
      if (drop >= least)
      {
        tips.push_back({ drop / range, top[roots[k]] });
      }
      parent[roots[k]] = highest;
    }
    parent[v] = highest;
  }
}

/// The isolines {d = t_i} at the 98 levels t_i = i · maxDistance / 99: each one's length L and flatness, the rms of
/// n · a over its segments (n the unit normal of the segment's triangle, a the normal of the isoline's best-fit plane):
/// 0 for a loop around a tube, 1 for a loop lying on a plate.
struct IsolineProfile
{
  std::array<double, kLevels> length{}, flatness{};
};

/// The profile over the triangles whose corners all have finite distance; origin a point near them (the tip), so that
/// the midpoints' spread does not cancel on a mesh far from 0.
IsolineProfile isolineProfile(const Points& positions, const Triangles& triangles, const std::vector<double>& distance,
  const std::vector<std::int32_t>& faces, double maxDistance, const Eigen::Vector3d& origin)
{
  IsolineProfile profile;
  // Per level, over the segments weighted by length: Σ w m and Σ w m mᵀ of the midpoints m, Σ w n nᵀ of the normals.
  std::vector<Eigen::Vector3d> sumMidpoint(kLevels, Eigen::Vector3d::Zero());
  std::vector<Eigen::Matrix3d> sumMidpointOuter(kLevels, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Matrix3d> sumNormalOuter(kLevels, Eigen::Matrix3d::Zero());
  const double step = maxDistance / (kLevels + 1);
  for (const std::int32_t f : faces)
  {
    std::array<std::int32_t, 3> c{ triangles(f, 0), triangles(f, 1), triangles(f, 2) };
    std::sort(c.begin(), c.end(), [&](std::int32_t a, std::int32_t b) { return distance[a] < distance[b]; });
    const double d0 = distance[c[0]], d1 = distance[c[1]], d2 = distance[c[2]];
    if (!(d2 > d0))
    {
      continue;
    }
    const Eigen::Vector3d p0 = positions.row(c[0]).transpose() - origin, p1 = positions.row(c[1]).transpose() - origin,
                          p2 = positions.row(c[2]).transpose() - origin;
    Eigen::Vector3d normal = (p1 - p0).cross(p2 - p0);
    const double normalLength = normal.norm();
    normal = normalLength > 0.0 ? Eigen::Vector3d(normal / normalLength) : Eigen::Vector3d::Zero();
    const Eigen::Matrix3d normalOuter = normal * normal.transpose();
    const int first = std::max(1, static_cast<int>(std::floor(d0 / step)));
    const int last = std::min(kLevels, static_cast<int>(std::ceil(d2 / step)));
    for (int i = first; i <= last; ++i)
    {
      const double t = i * step;
      if (!(t > d0 && t < d2))
      {
        continue;
      }
      const Eigen::Vector3d across = p0 + (t - d0) / (d2 - d0) * (p2 - p0);
      const Eigen::Vector3d side = t < d1 ? Eigen::Vector3d(p0 + (t - d0) / (d1 - d0) * (p1 - p0))
                                          : Eigen::Vector3d(p1 + (t - d1) / (d2 - d1) * (p2 - p1));
      const double w = (side - across).norm();
      const Eigen::Vector3d midpoint = 0.5 * (side + across);
      profile.length[i - 1] += w;
      sumMidpoint[i - 1] += w * midpoint;
      sumMidpointOuter[i - 1] += w * midpoint * midpoint.transpose();
      sumNormalOuter[i - 1] += w * normalOuter;
    }
  }
  for (int i = 0; i < kLevels; ++i)
  {
    const double w = profile.length[i];
    if (!(w > 0.0))
    {
      continue;
    }
    const Eigen::Vector3d mean = sumMidpoint[i] / w;
    const Eigen::Matrix3d spread = sumMidpointOuter[i] / w - mean * mean.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(spread);
    const Eigen::Vector3d planeNormal = solver.eigenvectors().col(0); // the least-spread direction
    profile.flatness[i] = std::sqrt(std::max(0.0, planeNormal.dot(sumNormalOuter[i] * planeNormal) / w));
  }
  return profile;
}

/// The root level's index j ≥ 1 (0-based over the levels), or −1 when the cross-section never widens enough.
int rootLevel(const IsolineProfile& profile, const LimbOptions& options)
{
  const std::array<double, kLevels>& length = profile.length;
  int i = 1;
  while (i < kLevels - 1 && length[i + 1] >= length[i])
  {
    ++i;
  }
  double least = length[i];
  int j = i;
  for (; j < kLevels; ++j)
  {
    least = std::min(least, length[j]);
    if (length[j] > options.rootGrowth * least)
    {
      break;
    }
  }
  if (j == kLevels)
  {
    return -1;
  }
  // A limb that widens gradually (a hind leg into its thigh) goes on up while its cross-section keeps widening,
  // stays narrow beside the widest one beyond and wraps around the shape; a chair's leg stops at the seat, where the
  // isoline lies flat on the plate.
  const double widest = *std::max_element(length.begin() + j, length.end());
  while (j + 1 < kLevels && length[j + 1] > length[j] && length[j] < options.extensionShare * widest &&
    profile.flatness[j + 1] < options.plateFlatness)
  {
    ++j;
  }
  return j;
}

std::vector<std::int32_t> analyse(const Points& positions, const Triangles& triangles, const LimbOptions& options)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  std::vector<std::int32_t> limb(n, -1);
  if (n == 0 || options.maximumLimbs == 0)
  {
    return limb;
  }
  const MeshTopology topology = buildMeshTopology(n, triangles);
  const SparseRows graph = buildOneRings(triangles, topology);
  GeodesicBalls balls(positions, graph);
  const Eigen::VectorXd area = lumpedMass(positions, triangles); // a third of each triangle per corner
  // Components, each vertex's and each triangle's.
  std::vector<std::int32_t> componentOf(n, -1);
  std::vector<std::vector<std::int32_t>> components;
  for (std::size_t s = 0; s < n; ++s)
  {
    if (componentOf[s] >= 0)
    {
      continue;
    }
    const auto id = static_cast<std::int32_t>(components.size());
    components.emplace_back(1, static_cast<std::int32_t>(s));
    componentOf[s] = id;
    for (std::size_t k = 0; k < components.back().size(); ++k)
    {
      const std::int32_t v = components.back()[k];
      for (std::int64_t e = graph.rowStart[v]; e < graph.rowStart[v + 1]; ++e)
      {
        if (componentOf[graph.column[e]] < 0)
        {
          componentOf[graph.column[e]] = id;
          components.back().push_back(graph.column[e]);
        }
      }
    }
  }
  std::vector<std::vector<std::int32_t>> facesOf(components.size());
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    facesOf[componentOf[triangles(f, 0)]].push_back(static_cast<std::int32_t>(f));
  }

  // The persistent tips of every component's AGD.
  std::vector<double> distance(n, kUnreached), nearest(n, kUnreached), agd(n, 0.0);
  std::vector<std::int32_t> reached, parent(n, -1), top(n, -1);
  std::vector<Tip> tips;
  for (const std::vector<std::int32_t>& component : components)
  {
    if (component.size() < 3)
    {
      continue;
    }
    shortestPaths(balls, component.front(), distance, reached);
    std::int32_t source = farthest(component, distance);
    const int sources = static_cast<int>(std::min<std::size_t>(options.sources, component.size()));
    for (int k = 0; k < sources; ++k)
    {
      shortestPaths(balls, source, distance, reached);
      for (const std::int32_t v : component)
      {
        agd[v] += distance[v] / sources;
        nearest[v] = std::min(nearest[v], distance[v]);
      }
      source = farthest(component, nearest);
    }
    persistentTips(graph, component, agd, options.persistence, parent, top, tips);
  }
  std::sort(tips.begin(), tips.end(), [](const Tip& a, const Tip& b) {
    return a.persistence != b.persistence ? a.persistence > b.persistence : a.vertex < b.vertex;
  });
  const std::size_t tried = 2 * static_cast<std::size_t>(options.maximumLimbs);
  if (tips.size() > tried)
  {
    tips.resize(tried);
  }

  // Each tip's limb, up to where its cross-section widens.
  std::int32_t found = 0;
  for (const Tip& tip : tips)
  {
    if (found >= options.maximumLimbs)
    {
      break;
    }
    if (limb[tip.vertex] >= 0)
    {
      continue;
    }
    shortestPaths(balls, tip.vertex, distance, reached);
    double maxDistance = 0.0;
    for (const std::int32_t v : reached)
    {
      maxDistance = std::max(maxDistance, distance[v]);
    }
    if (!(maxDistance > 0.0))
    {
      continue;
    }
    const IsolineProfile profile = isolineProfile(positions, triangles, distance, facesOf[componentOf[tip.vertex]],
      maxDistance, positions.row(tip.vertex).transpose());
    const int root = rootLevel(profile, options);
    if (root < 1)
    {
      continue;
    }
    const double reach = root * maxDistance / (kLevels + 1); // t_{j−1}: the levels are t_i = i · step, i from 1
    double limbArea = 0.0;
    for (const std::int32_t v : reached)
    {
      if (distance[v] <= reach && limb[v] < 0)
      {
        limbArea += area[v];
      }
    }
    if (!(limbArea > 0.0) || reach / std::sqrt(limbArea) < options.elongation)
    {
      continue;
    }
    for (const std::int32_t v : reached)
    {
      if (distance[v] <= reach && limb[v] < 0)
      {
        limb[v] = found;
      }
    }
    ++found;
  }
  return limb;
}

/// The vertices clustered on a voxel grid fine enough for at most `clusters` occupied cells (each vertex's cluster
/// in cluster), the clusters' mean positions and the triangles between three distinct clusters, once each.
void clusterOnGrid(const Points& positions, const Triangles& triangles, std::size_t clusters,
  std::vector<std::int32_t>& cluster, Points& coarsePositions, Triangles& coarseTriangles)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  const double totalArea = surfaceArea(positions, triangles);
  const Eigen::RowVector3d low = positions.colwise().minCoeff();
  const Eigen::RowVector3d extent = positions.colwise().maxCoeff() - low;
  double cell = std::sqrt(std::max(totalArea, 1e-300) / static_cast<double>(clusters));
  cell = std::max(cell, extent.maxCoeff() * 1e-6);
  std::unordered_map<std::int64_t, std::int32_t> cellIndex;
  cluster.assign(n, -1);
  for (int attempt = 0; attempt < 64; ++attempt)
  {
    cellIndex.clear();
    bool fits = true;
    for (std::size_t v = 0; v < n && fits; ++v)
    {
      const Eigen::Array3d q = ((positions.row(v) - low) / cell).array().floor();
      const std::int64_t key = (static_cast<std::int64_t>(q(0)) * 2097152 + static_cast<std::int64_t>(q(1))) * 2097152 +
        static_cast<std::int64_t>(q(2));
      const auto [it, inserted] = cellIndex.emplace(key, static_cast<std::int32_t>(cellIndex.size()));
      cluster[v] = it->second;
      fits = cellIndex.size() <= clusters;
    }
    if (fits)
    {
      break;
    }
    cell *= 1.25;
  }
  const std::size_t m = cellIndex.size();
  coarsePositions = Points::Zero(static_cast<Eigen::Index>(m), 3);
  std::vector<double> count(m, 0.0);
  for (std::size_t v = 0; v < n; ++v)
  {
    coarsePositions.row(cluster[v]) += positions.row(v);
    count[cluster[v]] += 1.0;
  }
  for (std::size_t c = 0; c < m; ++c)
  {
    coarsePositions.row(static_cast<Eigen::Index>(c)) /= count[c];
  }
  std::vector<std::array<std::int32_t, 3>> kept;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f)
  {
    std::array<std::int32_t, 3> c{ cluster[triangles(f, 0)], cluster[triangles(f, 1)], cluster[triangles(f, 2)] };
    if (c[0] != c[1] && c[1] != c[2] && c[0] != c[2])
    {
      std::sort(c.begin(), c.end());
      kept.push_back(c);
    }
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  coarseTriangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t f = 0; f < kept.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      coarseTriangles(static_cast<Eigen::Index>(f), k) = kept[f][k];
    }
  }
}
} // namespace

std::vector<std::int32_t> limbRegions(const Points& positions, const Triangles& triangles, const LimbOptions& options)
{
  if (options.sources < 1 || !(options.persistence > 0.0 && options.persistence <= 1.0) ||
    !(options.rootGrowth > 1.0) || !std::isfinite(options.rootGrowth) || !(options.elongation >= 0.0) ||
    !std::isfinite(options.elongation) || !(options.extensionShare >= 0.0 && options.extensionShare <= 1.0) ||
    !(options.plateFlatness >= 0.0 && options.plateFlatness <= 1.0) || options.maximumLimbs < 0 ||
    options.coarseVertices < 100)
  {
    throw std::invalid_argument("the limb regions need ≥ 1 sources, a persistence in (0, 1], a finite root growth "
                                "> 1, a finite elongation ≥ 0, an extension share and a plate flatness in [0, 1], "
                                "≥ 0 limbs and a coarse size ≥ 100 vertices");
  }
  const Eigen::Index n = positions.rows();
  if (triangles.size() > 0 && (triangles.minCoeff() < 0 || triangles.maxCoeff() >= n))
  {
    throw std::invalid_argument("a triangle corner is not a vertex of the " + std::to_string(n) + " given");
  }
  // Points no triangle uses (a clipped mesh's, a line cell's) take no part: they would count towards the coarse size
  // and the grid, and a piece of a distributed mesh may hold other such points than the whole.
  std::vector<std::int32_t> used(static_cast<std::size_t>(n), -1);
  std::int32_t usedCount = 0;
  for (Eigen::Index k = 0; k < triangles.size(); ++k)
  {
    std::int32_t& slot = used[static_cast<std::size_t>(triangles.data()[k])];
    if (slot < 0)
    {
      slot = 0;
      ++usedCount;
    }
  }
  if (usedCount < n)
  {
    Points compactPositions(usedCount, 3);
    std::int32_t next = 0;
    for (Eigen::Index v = 0; v < n; ++v)
    {
      if (used[static_cast<std::size_t>(v)] >= 0)
      {
        used[static_cast<std::size_t>(v)] = next;
        compactPositions.row(next++) = positions.row(v);
      }
    }
    Triangles compactTriangles(triangles.rows(), 3);
    for (Eigen::Index k = 0; k < triangles.size(); ++k)
    {
      compactTriangles.data()[k] = used[static_cast<std::size_t>(triangles.data()[k])];
    }
    const std::vector<std::int32_t> compact = limbRegions(compactPositions, compactTriangles, options);
    std::vector<std::int32_t> limb(static_cast<std::size_t>(n), -1);
    for (Eigen::Index v = 0; v < n; ++v)
    {
      if (used[static_cast<std::size_t>(v)] >= 0)
      {
        limb[static_cast<std::size_t>(v)] = compact[static_cast<std::size_t>(used[static_cast<std::size_t>(v)])];
      }
    }
    return limb;
  }
  if (static_cast<std::size_t>(n) <= options.coarseVertices)
  {
    return analyse(positions, triangles, options);
  }
  std::vector<std::int32_t> cluster;
  Points coarsePositions;
  Triangles coarseTriangles;
  clusterOnGrid(positions, triangles, options.coarseVertices, cluster, coarsePositions, coarseTriangles);
  const std::vector<std::int32_t> coarse = analyse(coarsePositions, coarseTriangles, options);
  std::vector<std::int32_t> limb(static_cast<std::size_t>(n));
  for (Eigen::Index v = 0; v < n; ++v)
  {
    limb[static_cast<std::size_t>(v)] = coarse[cluster[static_cast<std::size_t>(v)]];
  }
  return limb;
}

} // namespace lps
