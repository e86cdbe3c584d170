#include "MinimumCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <tuple>
#include <vector>

namespace lps
{
namespace
{

struct Arc
{
  int a, b;
  double capacity;
};

/// The capacity of the cut whose source side is `sourceSide` (bit v: node v; the source is on it, the sink not).
double cutCapacity(const std::vector<Arc>& arcs, int nodes, unsigned sourceSide)
{
  const auto onSource = [&](int v) { return v == nodes || (v < nodes && ((sourceSide >> v) & 1u)); };
  double sum = 0.0;
  for (const Arc& arc : arcs)
  {
    if (onSource(arc.a) && !onSource(arc.b))
    {
      sum += arc.capacity;
    }
  }
  return sum;
}

/// Every way of solving: push-relabel first (the default), the search trees alone, and push-relabel stopped early.
struct Solver
{
  MinimumCut::Method method;
  std::size_t workBound; ///< SIZE_MAX: the default bound
};
const Solver solvers[] = { { MinimumCut::Method::PushRelabelFirst, SIZE_MAX },
  { MinimumCut::Method::SearchTrees, SIZE_MAX }, { MinimumCut::Method::PushRelabelFirst, 3 } };

MinimumCut makeCut(int nodes, const Solver& solver)
{
  MinimumCut cut(nodes, solver.method);
  if (solver.workBound != SIZE_MAX)
  {
    cut.setPushRelabelWorkBound(solver.workBound);
  }
  return cut;
}

TEST(MinimumCut, MatchesEveryCutOfSmallRandomGraphs)
{
  for (const Solver& solver : solvers)
  {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> capacity(0.0, 1.0);
    for (int trial = 0; trial < 400; ++trial)
    {
      const int nodes = 1 + trial % 9;
      std::vector<Arc> arcs;
      MinimumCut cut = makeCut(nodes, solver);
      const int edges = static_cast<int>(random() % (3 * nodes + 1));
      for (int e = 0; e < edges; ++e)
      {
        const int a = static_cast<int>(random() % (nodes + 2)), b = static_cast<int>(random() % (nodes + 2));
        if (a == b)
        {
          continue;
        }
        // Some capacities exactly zero or equal, so that minimum cuts tie.
        const double forward = random() % 4 == 0 ? 0.0 : std::round(4 * capacity(random)) / 4;
        const double backward = random() % 2 == 0 ? 0.0 : capacity(random);
        cut.addEdge(a, b, forward, backward);
        arcs.push_back({ a, b, forward });
        arcs.push_back({ b, a, backward });
      }
      const double flow = cut.solve();
      double best = INFINITY;
      for (unsigned side = 0; side < (1u << nodes); ++side)
      {
        best = std::min(best, cutCapacity(arcs, nodes, side));
      }
      ASSERT_NEAR(flow, best, 1e-9) << "trial " << trial;
      // The side reported is the minimal minimum cut: the intersection of the source sides of all minimum cuts.
      unsigned minimal = (1u << nodes) - 1;
      for (unsigned side = 0; side < (1u << nodes); ++side)
      {
        if (cutCapacity(arcs, nodes, side) <= best + 1e-9)
        {
          minimal &= side;
        }
      }
      for (int v = 0; v < nodes; ++v)
      {
        EXPECT_EQ(cut.onSourceSide(v), ((minimal >> v) & 1u) != 0) << "trial " << trial << ", node " << v;
      }
    }
  }
}

TEST(MinimumCut, LongChainIsLimitedByItsWeakestLink)
{
  // 100,000 nodes in a row: the search walks long paths without recursion.
  const int nodes = 100000;
  MinimumCut cut(nodes);
  cut.addEdge(cut.source(), 0, 5.0);
  for (int v = 0; v + 1 < nodes; ++v)
  {
    cut.addEdge(v, v + 1, v == 61234 ? 0.5 : 2.0);
  }
  cut.addEdge(nodes - 1, cut.sink(), 5.0);
  EXPECT_DOUBLE_EQ(cut.solve(), 0.5);
  EXPECT_TRUE(cut.onSourceSide(61234));
  EXPECT_FALSE(cut.onSourceSide(61235));
}

TEST(MinimumCut, EverySolverGivesTheSameCutOnGridsWithTies)
{
  // Band-like graphs: a 60 × 60 grid, capacities from a few values (so that minimum cuts tie), terminal
  // capacities on some nodes, as the expansion moves make them. The default, the search trees alone and
  // push-relabel stopped after a little work must agree on the flow and on the minimal cut.
  const int side = 60, nodes = side * side;
  std::mt19937 random(11);
  for (int trial = 0; trial < 20; ++trial)
  {
    std::vector<std::tuple<int, int, double, double>> edges;
    for (int v = 0; v < nodes; ++v)
    {
      const double toTerminal = static_cast<double>(random() % 5);
      if (random() % 3 == 0)
      {
        edges.emplace_back(random() % 2 ? nodes : v, random() % 2 ? v : nodes + 1, toTerminal, 0.0);
      }
      for (const int w : { v + 1, v + side })
      {
        if ((w == v + 1 && w % side == 0) || w >= nodes)
        {
          continue;
        }
        edges.emplace_back(v, w, static_cast<double>(1 + random() % 4), static_cast<double>(random() % 3));
      }
    }
    std::vector<double> flows;
    std::vector<std::vector<bool>> sides;
    for (const std::size_t bound : { SIZE_MAX, std::size_t(0), std::size_t(500) })
    {
      for (const MinimumCut::Method method : { MinimumCut::Method::PushRelabelFirst, MinimumCut::Method::SearchTrees })
      {
        MinimumCut cut = makeCut(nodes, { method, bound });
        for (const auto& [a, b, forward, backward] : edges)
        {
          if (a != b)
          {
            cut.addEdge(a, b, forward, backward);
          }
        }
        flows.push_back(cut.solve());
        std::vector<bool> sourceSide(nodes);
        for (int v = 0; v < nodes; ++v)
        {
          sourceSide[v] = cut.onSourceSide(v);
        }
        sides.push_back(sourceSide);
      }
    }
    for (std::size_t k = 1; k < flows.size(); ++k)
    {
      EXPECT_NEAR(flows[k], flows[0], 1e-9 * (1.0 + flows[0])) << "trial " << trial << ", solver " << k;
      EXPECT_EQ(sides[k], sides[0]) << "trial " << trial << ", solver " << k;
    }
  }
}

TEST(MinimumCut, RefusesBadEdges)
{
  MinimumCut cut(3);
  EXPECT_THROW(cut.addEdge(0, 0, 1.0), std::invalid_argument);
  EXPECT_THROW(cut.addEdge(0, 5, 1.0), std::invalid_argument);
  EXPECT_THROW(cut.addEdge(-1, 1, 1.0), std::invalid_argument);
  EXPECT_THROW(cut.addEdge(0, 1, -1.0), std::invalid_argument);
  EXPECT_THROW(cut.addEdge(0, 1, 1.0, NAN), std::invalid_argument);
  EXPECT_THROW(cut.addEdge(0, 1, INFINITY), std::invalid_argument);
  EXPECT_THROW(MinimumCut(-1), std::invalid_argument);
  EXPECT_DOUBLE_EQ(MinimumCut(0).solve(), 0.0);
}

} // namespace
} // namespace lps
