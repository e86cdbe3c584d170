#include "MinimumCut.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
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

TEST(MinimumCut, MatchesEveryCutOfSmallRandomGraphs)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> capacity(0.0, 1.0);
  for (int trial = 0; trial < 400; ++trial)
  {
    const int nodes = 1 + trial % 9;
    std::vector<Arc> arcs;
    MinimumCut cut(nodes);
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
