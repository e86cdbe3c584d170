#include "CoarseHeatSpace.h"

#include "GeodesicBall.h"
#include "MeshTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace lps
{
namespace
{
/// The greedy cover: seeds in index order, each a vertex farther than `spacing` from every earlier seed; each
/// seed's geodesic ball of that radius (GeodesicBall.h) claims the vertices it is strictly nearer to than every
/// earlier seed. A vertex's nearest seed lies within spacing of it, so owner = the nearest seed along edges (ties:
/// the earlier seed).
std::vector<std::int32_t> nearestSeeds(
  const Points& positions, const SparseRows& rings, double spacing, std::int32_t& seedCount)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  std::vector<double> distance(n, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> owner(n, -1);
  seedCount = 0;
  GeodesicBalls balls(positions, rings);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (distance[v] <= spacing)
    {
      continue;
    }
    const std::int32_t seed = seedCount++;
    for (const BallVertex& reached : balls.ball(v, spacing))
    {
      if (reached.distance < distance[reached.vertex])
      {
        distance[reached.vertex] = reached.distance;
        owner[reached.vertex] = seed;
      }
    }
  }
  return owner;
}

using RowSparse = Eigen::SparseMatrix<double, Eigen::RowMajor>;

/// PᵀMP and PᵀLP, a coarse row at a time: row a = Σ_i P_ia (M_i P_i + Σ_j L_ij P_j) over the vertices i in the
/// support of aggregate a, gathered in a dense scratch row; both are symmetric, so row a is stored as column a.
/// (Faster here than Eigen's general sparse products, which sort and convert.)
void galerkin(const RowSparse& P, const Eigen::SparseMatrix<double>& byAggregate, const Eigen::SparseMatrix<double>& L,
  const Eigen::VectorXd& mass, Eigen::SparseMatrix<double>& coarseMass, Eigen::SparseMatrix<double>& coarseStiffness,
  const ParallelFor& parallelFor)
{
  const Eigen::Index nc = P.cols();
  struct Entry
  {
    int column;
    double mass, stiffness;
  };
  std::vector<std::vector<Entry>> rows(static_cast<std::size_t>(nc));
  parallelFor(static_cast<std::size_t>(nc), [&](std::size_t begin, std::size_t end) {
    std::vector<double> massScratch(static_cast<std::size_t>(nc), 0.0),
      stiffnessScratch(static_cast<std::size_t>(nc), 0.0);
    std::vector<char> seen(static_cast<std::size_t>(nc), 0);
    std::vector<int> touched;
    auto add = [&](int b) {
      if (!seen[b])
      {
        seen[b] = 1;
        touched.push_back(b);
      }
    };
    for (std::size_t a = begin; a < end; ++a)
    {
      touched.clear();
      for (Eigen::SparseMatrix<double>::InnerIterator vertex(byAggregate, static_cast<Eigen::Index>(a)); vertex;
           ++vertex)
      {
        const Eigen::Index i = vertex.row();
        const double pia = vertex.value();
        for (RowSparse::InnerIterator it(P, i); it; ++it)
        {
          add(static_cast<int>(it.col()));
          massScratch[it.col()] += pia * mass[i] * it.value();
        }
        for (Eigen::SparseMatrix<double>::InnerIterator l(L, i); l; ++l) // column i of L is its row i
        {
          const double weight = pia * l.value();
          for (RowSparse::InnerIterator it(P, l.row()); it; ++it)
          {
            add(static_cast<int>(it.col()));
            stiffnessScratch[it.col()] += weight * it.value();
          }
        }
      }
      std::sort(touched.begin(), touched.end());
      rows[a].reserve(touched.size());
      for (const int b : touched)
      {
        rows[a].push_back({ b, massScratch[b], stiffnessScratch[b] });
        massScratch[b] = stiffnessScratch[b] = 0.0;
        seen[b] = 0;
      }
    }
  });
  std::vector<int> start(static_cast<std::size_t>(nc) + 1, 0);
  for (Eigen::Index a = 0; a < nc; ++a)
  {
    start[a + 1] = start[a] + static_cast<int>(rows[a].size());
  }
  for (Eigen::SparseMatrix<double>* out : { &coarseMass, &coarseStiffness })
  {
    out->resize(nc, nc);
    out->resizeNonZeros(start[nc]);
    std::copy(start.begin(), start.end(), out->outerIndexPtr());
  }
  for (Eigen::Index a = 0; a < nc; ++a)
  {
    for (std::size_t e = 0; e < rows[a].size(); ++e)
    {
      const int at = start[a] + static_cast<int>(e);
      coarseMass.innerIndexPtr()[at] = coarseStiffness.innerIndexPtr()[at] = rows[a][e].column;
      coarseMass.valuePtr()[at] = rows[a][e].mass;
      coarseStiffness.valuePtr()[at] = rows[a][e].stiffness;
    }
  }
}
} // namespace

CoarseHeatSpace buildCoarseHeatSpace(const Points& positions, const Triangles& triangles,
  const Eigen::SparseMatrix<double>& L, const Eigen::VectorXd& mass, double spacing, double radius,
  const ParallelFor& parallelFor)
{
  const std::size_t n = static_cast<std::size_t>(positions.rows());
  if (!(spacing > 0.0) || !std::isfinite(spacing) || !(radius >= 1.0) || !std::isfinite(radius))
  {
    throw std::invalid_argument("the coarse space needs a spacing > 0 and a radius >= 1, got " +
      std::to_string(spacing) + " and " + std::to_string(radius));
  }
  if (static_cast<std::size_t>(L.rows()) != n || static_cast<std::size_t>(mass.size()) != n)
  {
    throw std::invalid_argument("the coarse space's stiffness and masses belong to another mesh");
  }
  const SparseRows rings = buildOneRings(triangles, buildMeshTopology(n, triangles, parallelFor), parallelFor);
  CoarseHeatSpace space;
  std::int32_t nc = 0;
  space.aggregateOf = nearestSeeds(positions, rings, spacing, nc);
  const std::vector<std::int32_t>& aggregate = space.aggregateOf;

  // Centroids and the aggregates' adjacency (sorted, unique, self included).
  Eigen::MatrixXd centroid = Eigen::MatrixXd::Zero(nc, 3);
  Eigen::VectorXd weight = Eigen::VectorXd::Zero(nc);
  std::vector<std::vector<std::int32_t>> neighbours(static_cast<std::size_t>(nc));
  for (std::size_t v = 0; v < n; ++v)
  {
    const std::int32_t a = aggregate[v];
    centroid.row(a) += mass[static_cast<Eigen::Index>(v)] * positions.row(static_cast<Eigen::Index>(v));
    weight[a] += mass[static_cast<Eigen::Index>(v)];
    neighbours[a].push_back(a);
    for (std::int64_t e = rings.rowStart[v]; e < rings.rowStart[v + 1]; ++e)
    {
      const std::int32_t b = aggregate[rings.column[e]];
      if (b != a)
      {
        neighbours[a].push_back(b);
      }
    }
  }
  for (std::int32_t a = 0; a < nc; ++a)
  {
    centroid.row(a) /= weight[a];
    std::sort(neighbours[a].begin(), neighbours[a].end());
    neighbours[a].erase(std::unique(neighbours[a].begin(), neighbours[a].end()), neighbours[a].end());
  }

  // P: compactly supported weights over the own and neighbouring aggregates. The own aggregate keeps a floor, so
  // that every row has a positive entry even where a seed's centroid lies past the support.
  const double support = radius * spacing;
  // Row v's columns are among neighbours[own]: rows are filled concurrently into that much room, then packed.
  std::vector<int> room(n + 1, 0);
  for (std::size_t v = 0; v < n; ++v)
  {
    room[v + 1] = room[v] + static_cast<int>(neighbours[aggregate[v]].size());
  }
  std::vector<int> roomyColumn(static_cast<std::size_t>(room[n])), rowStart(n + 1, 0);
  std::vector<double> roomyValue(static_cast<std::size_t>(room[n]));
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      const std::int32_t own = aggregate[v];
      int* column = roomyColumn.data() + room[v];
      double* value = roomyValue.data() + room[v];
      int count = 0;
      double total = 0.0;
      for (const std::int32_t b : neighbours[own]) // ascending: the row's columns come out sorted
      {
        const double r = (positions.row(static_cast<Eigen::Index>(v)) - centroid.row(b)).norm() / support;
        double w = r < 1.0 ? (1.0 - r * r) * (1.0 - r * r) : 0.0;
        if (b == own)
        {
          w = std::max(w, 1e-6);
        }
        if (w > 0.0)
        {
          column[count] = b;
          value[count++] = w;
          total += w;
        }
      }
      for (int e = 0; e < count; ++e)
      {
        value[e] /= total;
      }
      rowStart[v + 1] = count; // a count here, the row's end after the sum below
    }
  });
  for (std::size_t v = 0; v < n; ++v)
  {
    rowStart[v + 1] += rowStart[v];
  }
  RowSparse& P = space.prolongation;
  P.resize(static_cast<Eigen::Index>(n), nc);
  P.resizeNonZeros(rowStart[n]);
  std::copy(rowStart.begin(), rowStart.end(), P.outerIndexPtr());
  parallelFor(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v)
    {
      std::copy_n(roomyColumn.data() + room[v], rowStart[v + 1] - rowStart[v], P.innerIndexPtr() + rowStart[v]);
      std::copy_n(roomyValue.data() + room[v], rowStart[v + 1] - rowStart[v], P.valuePtr() + rowStart[v]);
    }
  });
  space.prolongationByAggregate = P; // column-major: the support of each aggregate
  galerkin(space.prolongation, space.prolongationByAggregate, L, mass, space.mass, space.stiffness, parallelFor);
  return space;
}

} // namespace lps
