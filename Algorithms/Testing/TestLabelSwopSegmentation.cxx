#include "LabelSwopSegmentation.h"
#include "LaplacianPyramidSignature.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <set>

namespace lps
{
namespace
{

/// Two spheres of radius 0.3 centred at x = ±0.7, joined by a tube of radius 0.1 along x, edges about 0.02.
test::Mesh dumbbell()
{
  return test::surfaceOfRevolution(
    [](double x) {
      const double d = std::abs(x) - 0.7;
      return std::max(std::sqrt(std::max(0.0, 0.09 - d * d)), std::abs(x) < 0.7 ? 0.1 : 0.0);
    },
    -1.0, 1.0, 0.02);
}

std::vector<double> levelOf(const test::Mesh& mesh, int level, double* sigma)
{
  SignatureOptions options;
  options.numberOfLevels = level;
  const SignatureResult r = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
  std::vector<double> values(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < values.size(); ++v)
  {
    values[v] = r.signature[v * level + level - 1];
  }
  *sigma = r.sigma;
  return values;
}

bool segmentsAreConnected(const test::Mesh& mesh, const std::vector<std::int32_t>& label, int segments)
{
  const std::size_t n = label.size();
  const SparseRows ring = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  std::vector<bool> seen(n, false);
  std::set<std::int32_t> started;
  for (std::size_t s = 0; s < n; ++s)
  {
    if (seen[s])
    {
      continue;
    }
    if (!started.insert(label[s]).second)
    {
      return false; // a second component with the same label
    }
    std::queue<std::size_t> queue;
    queue.push(s);
    seen[s] = true;
    while (!queue.empty())
    {
      const std::size_t u = queue.front();
      queue.pop();
      for (std::int64_t e = ring.rowStart[u]; e < ring.rowStart[u + 1]; ++e)
      {
        const std::size_t w = static_cast<std::size_t>(ring.column[e]);
        if (!seen[w] && label[w] == label[u])
        {
          seen[w] = true;
          queue.push(w);
        }
      }
    }
  }
  return static_cast<int>(started.size()) == segments;
}

TEST(LabelSwopSegmentation, LabelsAreContiguousConnectedAndOrderedBySize)
{
  const test::Mesh mesh = dumbbell();
  double sigma = 0.0;
  const std::vector<double> level = levelOf(mesh, 15, &sigma);
  for (const auto& [mode, merge] : { std::pair{ ExemplarMode::Maxima, MergeCriterion::BoundaryDensity },
         std::pair{ ExemplarMode::Minima, MergeCriterion::BoundaryDensity },
         std::pair{ ExemplarMode::Maxima, MergeCriterion::SignatureWard },
         std::pair{ ExemplarMode::Minima, MergeCriterion::SignatureWard } })
  {
    for (const int n : { 1, 2, 5 })
    {
      SegmentationOptions options;
      options.numberOfSegments = n;
      options.sigma = sigma;
      options.mode = mode;
      options.merge = merge;
      const SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
      ASSERT_EQ(r.segments, n);
      EXPECT_GE(r.exemplars, n);
      std::vector<int> sizes(n, 0);
      for (const std::int32_t l : r.vertexLabel)
      {
        ASSERT_GE(l, 0);
        ASSERT_LT(l, n);
        ++sizes[l];
      }
      for (int k = 1; k < n; ++k)
      {
        EXPECT_GE(sizes[k - 1], sizes[k]); // label 0 is the largest
      }
      EXPECT_TRUE(segmentsAreConnected(mesh, r.vertexLabel, n));
    }
  }
}

TEST(LabelSwopSegmentation, TheDumbbellIsClosedAndConsistentlyOriented)
{
  const test::Mesh mesh = dumbbell();
  std::map<std::pair<std::int32_t, std::int32_t>, int> directed;
  for (Eigen::Index f = 0; f < mesh.triangles.rows(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      ++directed[{ mesh.triangles(f, k), mesh.triangles(f, (k + 1) % 3) }];
    }
  }
  for (const auto& [edge, count] : directed)
  {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(directed.count({ edge.second, edge.first }), 1u);
  }
  EXPECT_EQ(mesh.positions.rows() - static_cast<Eigen::Index>(directed.size() / 2) + mesh.triangles.rows(), 2);
}

TEST(LabelSwopSegmentation, DefaultsSeparateTheTwoBulbsOfADumbbell)
{
  const test::Mesh mesh = dumbbell();
  double sigma = 0.0;
  const std::vector<double> level = levelOf(mesh, 15, &sigma);
  SegmentationOptions options; // Minima exemplars, Ward merge
  options.numberOfSegments = 2;
  options.sigma = sigma;
  const SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  ASSERT_EQ(r.segments, 2);
  // Each sphere (|x| > 0.55, away from the tube) lies in one segment, and the two spheres in different ones.
  int votes[2][2] = { { 0, 0 }, { 0, 0 } };
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const double x = mesh.positions(v, 0);
    if (std::abs(x) > 0.55)
    {
      ++votes[x > 0][r.vertexLabel[static_cast<std::size_t>(v)]];
    }
  }
  const int left = votes[0][0] > votes[0][1] ? 0 : 1;
  EXPECT_EQ(votes[0][1 - left], 0) << "left sphere split";
  EXPECT_EQ(votes[1][left], 0) << "right sphere shares the left sphere's label";
  EXPECT_GT(votes[1][1 - left], 0);
}

TEST(LabelSwopSegmentation, WardMergesTheBasinsWhoseMeansAreClosest)
{
  // A square of 4 bands along x with M = 0, 0.1, 5, 5.2; D from the steps gives the climb's basins. Ward joins the
  // two low bands and the two high bands before the big step, whatever the boundary densities say.
  const test::Mesh mesh = test::planarGrid(40);
  std::vector<double> level(static_cast<std::size_t>(mesh.positions.rows()));
  const double bands[4] = { 0.0, 0.1, 5.0, 5.2 };
  double xmax = mesh.positions.col(0).maxCoeff(), xmin = mesh.positions.col(0).minCoeff();
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    const double t = (mesh.positions(static_cast<Eigen::Index>(v), 0) - xmin) / (xmax - xmin);
    level[v] = bands[std::min(3, static_cast<int>(t * 4.0))];
  }
  SegmentationOptions options;
  options.numberOfSegments = 2;
  options.numberOfRings = 1;
  options.sigma = 1.0;
  const SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  ASSERT_EQ(r.segments, 2);
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    for (std::size_t u = 0; u < level.size(); u += 7)
    {
      // same segment exactly when on the same side of the big step (allowing the step's own vertices)
      if (std::abs(level[v] - 2.5) > 2.0 && std::abs(level[u] - 2.5) > 2.0)
      {
        EXPECT_EQ(r.vertexLabel[v] == r.vertexLabel[u], (level[v] > 2.5) == (level[u] > 2.5));
      }
    }
  }
}

TEST(LabelSwopSegmentation, TheShortCutRuleMergesANarrowNeckLast)
{
  // Three climb segments of 100 vertices: a body (mean 0), a patch beside it (mean 1, common boundary 20 long) and
  // a leg (mean 0.9, joined by a neck 2 long). Ward alone joins the leg, the nearer mean (cost 50 · 0.81 against
  // 50 · 1). With p = 2 the costs are 50 · (10 / 20)² = 12.5 for the patch and 40.5 · (10 / 2)² = 1012.5 for the
  // leg: the patch joins the body and the leg stays a part.
  SegmentGraph graph;
  graph.members = { 100.0, 100.0, 100.0 };
  graph.levelSum = { 0.0, 100.0, 90.0 };
  graph.first = { 0, 100, 200 };
  graph.edges = { { 0, 1, 0.0, 20.0, 0.0 }, { 0, 2, 0.0, 2.0, 0.0 } };
  SegmentationOptions options;
  options.numberOfSegments = 2;
  int segments = 0;
  options.shortCutExponent = 0.0;
  std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[0], label[2]);
  EXPECT_NE(label[0], label[1]);
  options.shortCutExponent = 2.0;
  label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_NE(label[0], label[2]);
  // A weak rule keeps Ward's order: p = 0.05 gives 50 · 0.5^0.05 = 48.3 against 40.5 · 5^0.05 = 43.9.
  options.shortCutExponent = 0.05;
  label = mergeSegments(graph, options, segments);
  EXPECT_EQ(label[0], label[2]);
}

TEST(LabelSwopSegmentation, TheCreaseFactorMakesACreaseCostMoreInProportion)
{
  // Three segments in a row 0–1–2 of 100 vertices each, means 0, 0.3, 0.4: Ward joins 1+2 (cost 0.5 against 4.5).
  // Their boundary (length 1) is a crease and the 0–1 boundary (length 9) flat: the crease's angle is 10× the
  // graph's mean, so with factor w its cost is × (1 + 10 w) / (1 + w) and the flat one's × 1 / (1 + w). Above
  // w = 0.8 the crease's cost, 0.5 (1 + 10 w), exceeds the flat one's 4.5: 0+1 joins first.
  SegmentGraph graph;
  graph.members = { 100.0, 100.0, 100.0 };
  graph.levelSum = { 0.0, 30.0, 40.0 };
  graph.first = { 0, 100, 200 };
  graph.edges = { { 0, 1, 0.0, 9.0, 0.0 }, { 1, 2, 0.0, 1.0, 0.8 } };
  SegmentationOptions options;
  options.numberOfSegments = 2;
  int segments = 0;
  for (const double factor : { 0.0, 0.1, 0.7 })
  {
    options.creaseFactor = factor;
    const std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
    ASSERT_EQ(segments, 2);
    EXPECT_EQ(label[1], label[2]) << factor;
    EXPECT_NE(label[0], label[1]) << factor;
  }
  options.creaseFactor = 0.9;
  std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_NE(label[1], label[2]);
  // Without a concave edge anywhere there is nothing to weigh: the plain Ward order, whatever the factor.
  graph.edges[1].concavity = 0.0;
  label = mergeSegments(graph, options, segments);
  EXPECT_EQ(label[1], label[2]);
  EXPECT_NE(label[0], label[1]);
  // Lengths and angles too small for the fixed-point sum (a mesh near 1e-300 in size): no factor, no overflow.
  graph.edges = { { 0, 1, 0.0, 9.0e-300, 0.0 }, { 1, 2, 0.0, 1.0e-300, 8.0e-301 } };
  label = mergeSegments(graph, options, segments);
  EXPECT_EQ(label[1], label[2]);
  EXPECT_NE(label[0], label[1]);
}

TEST(LabelSwopSegmentation, MergesAcrossRegionsComeLast)
{
  // Four segments in a ring 0–1–2–3–0, means 0, 0.1, 5, 5.1. Ward joins 0+1 and 2+3. With regions {0: −1, 1: 7,
  // 2: −1, 3: 7} those pairs cross regions: 0+2 and 1+3 join first, whatever their cost.
  SegmentGraph graph;
  graph.members = { 100.0, 100.0, 100.0, 100.0 };
  graph.levelSum = { 0.0, 10.0, 500.0, 510.0 };
  graph.first = { 0, 100, 200, 300 };
  graph.edges = { { 0, 1, 0.0, 1.0, 0.0 }, { 1, 2, 0.0, 1.0, 0.0 }, { 2, 3, 0.0, 1.0, 0.0 }, { 0, 3, 0.0, 1.0, 0.0 },
    { 0, 2, 0.0, 1.0, 0.0 }, { 1, 3, 0.0, 1.0, 0.0 } };
  SegmentationOptions options;
  options.numberOfSegments = 2;
  int segments = 0;
  std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_EQ(label[2], label[3]);
  graph.basin = { 0, 100, 200, 300 };
  graph.region = { -1, 7, -1, 7 };
  label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[0], label[2]);
  EXPECT_EQ(label[1], label[3]);
  EXPECT_NE(label[0], label[1]);
  // Down to one segment, the cross-region merge happens: regions order the merges, they never stop them.
  options.numberOfSegments = 1;
  label = mergeSegments(graph, options, segments);
  EXPECT_EQ(segments, 1);
}

TEST(LabelSwopSegmentation, ABasinsSmallPartsStayWithItsLargestPart)
{
  // Basin 10: a body part (segment 0, 100 vertices, region −1) and a sliver in region 0 (segment 1, 5 vertices,
  // below the share 0.15 of 105). Basin 20: segment 2, region 0, with segment 0's mean. Basin 30: segment 3, region
  // −1, mean far away. The sliver joins segment 0 and the pair stays in region −1: so 0+1 merges with 3 (same
  // region) before 2 (another region), although Ward prefers 2.
  SegmentGraph graph;
  graph.members = { 100.0, 5.0, 50.0, 80.0 };
  graph.levelSum = { 0.0, 0.0, 0.0, 800.0 };
  graph.first = { 0, 100, 105, 155 };
  graph.edges = { { 0, 1, 0.0, 1.0, 0.0 }, { 1, 2, 0.0, 1.0, 0.0 }, { 0, 3, 0.0, 1.0, 0.0 }, { 2, 3, 0.0, 1.0, 0.0 } };
  graph.basin = { 10, 10, 20, 30 };
  graph.region = { -1, 0, 0, -1 };
  SegmentationOptions options;
  options.numberOfSegments = 2;
  int segments = 0;
  std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[0], label[1]);
  EXPECT_EQ(label[0], label[3]);
  EXPECT_NE(label[0], label[2]);
  // With a share below the sliver's (5 / 105 = 0.048), the sliver is a segment of region 0 and joins segment 2
  // first (same region, equal means), before 0 and 3 (same region, far means).
  options.regionShare = 0.04;
  options.numberOfSegments = 3;
  label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 3);
  EXPECT_EQ(label[1], label[2]);
  EXPECT_NE(label[0], label[3]);
  EXPECT_NE(label[0], label[1]);
}

TEST(LabelSwopSegmentation, ASmallPartJoinsAPartItTouches)
{
  // One basin in three parts: 60 vertices in region −1, 30 in region 0, 10 in region 1 (below the share 0.15 of
  // 100) touching only the region-0 part. The sliver joins the part it touches, not the basin's largest part, and
  // takes its region: with n = 2 the segments are {0} and {1, 2}.
  SegmentGraph graph;
  graph.members = { 60.0, 30.0, 10.0 };
  graph.levelSum = { 0.0, 30.0, 10.0 };
  graph.first = { 0, 60, 90 };
  graph.edges = { { 0, 1, 0.0, 1.0, 0.0 }, { 1, 2, 0.0, 1.0, 0.0 } };
  graph.basin = { 5, 5, 5 };
  graph.region = { -1, 0, 1 };
  SegmentationOptions options;
  options.numberOfSegments = 2;
  int segments = 0;
  const std::vector<std::int32_t> label = mergeSegments(graph, options, segments);
  ASSERT_EQ(segments, 2);
  EXPECT_EQ(label[1], label[2]);
  EXPECT_NE(label[0], label[1]);
}

TEST(LabelSwopSegmentation, RegionsKeepALimbApartOnAMesh)
{
  // The dumbbell's two bulbs with a constant signature but for noise: without regions the merge follows the
  // noise; with the right bulb as a region, n = 2 gives exactly the bulb (up to the climb basins that straddle it,
  // which go with their larger part).
  const test::Mesh mesh = dumbbell();
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<double> level(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    level[v] = std::sin(17.0 * mesh.positions(static_cast<Eigen::Index>(v), 1)) *
      std::cos(13.0 * mesh.positions(static_cast<Eigen::Index>(v), 2));
  }
  std::vector<std::int32_t> region(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    if (mesh.positions(static_cast<Eigen::Index>(v), 0) > 0.0)
    {
      region[v] = 0;
    }
  }
  SegmentationOptions options;
  options.numberOfSegments = 2;
  options.sigma = 0.1;
  const SegmentationOperators operators = buildSegmentationOperators(n, mesh.triangles);
  const SegmentationResult result =
    labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, operators, serialFor, region);
  ASSERT_EQ(result.segments, 2);
  std::size_t agree = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    agree += (result.vertexLabel[v] == result.vertexLabel[0]) == (region[v] == region[0]);
  }
  EXPECT_GT(static_cast<double>(agree), 0.9 * static_cast<double>(n));
  const SegmentationResult plain = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, operators);
  std::size_t plainAgree = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    plainAgree += (plain.vertexLabel[v] == plain.vertexLabel[0]) == (region[v] == region[0]);
  }
  EXPECT_LT(static_cast<double>(plainAgree), 0.8 * static_cast<double>(n)) << plainAgree << " of " << n;
  // Bad regions: wrong size, out of range; a bad share.
  EXPECT_THROW(labelSwopSegmentation(
                 mesh.positions, mesh.triangles, level, options, operators, serialFor, std::vector<std::int32_t>(3, 0)),
    std::invalid_argument);
  for (const std::int32_t bad : { -2, kMaximumRegions })
  {
    std::vector<std::int32_t> wrong(region);
    wrong[5] = bad;
    EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, operators, serialFor, wrong),
      std::invalid_argument);
  }
  for (const double share : { 0.0, 1.5, std::nan("") })
  {
    SegmentationOptions badShare = options;
    badShare.regionShare = share;
    EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, badShare, operators, serialFor, region),
      std::invalid_argument);
  }
}

TEST(LabelSwopSegmentation, DensityIsTheKernelSumOfTheVariation)
{
  const test::Mesh mesh = test::icosphere(2);
  std::vector<double> level(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    level[v] = mesh.positions(static_cast<Eigen::Index>(v), 2); // M = z
  }
  SegmentationOptions options;
  options.numberOfRings = 0; // B(v, 0) = {v}: N = 0, D = 0 everywhere
  options.sigma = 0.3;
  SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  for (std::size_t v = 0; v < level.size(); ++v)
  {
    EXPECT_EQ(r.variation[v], 0.0);
    EXPECT_EQ(r.density[v], 0.0);
  }
  options.numberOfRings = 1;
  r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  const SparseRows ring = buildOneRings(mesh.triangles, buildMeshTopology(level.size(), mesh.triangles));
  for (std::size_t v = 0; v < level.size(); v += 17)
  {
    double variation = 0.0;
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      variation = std::max(variation, std::abs(level[v] - level[ring.column[e]]));
    }
    EXPECT_NEAR(r.variation[v], variation, 1e-15);
    double density = r.variation[v];
    for (std::int64_t e = ring.rowStart[v]; e < ring.rowStart[v + 1]; ++e)
    {
      const std::size_t u = static_cast<std::size_t>(ring.column[e]);
      density +=
        r.variation[u] * std::exp(-(mesh.positions.row(v) - mesh.positions.row(u)).squaredNorm() / (2 * 0.3 * 0.3));
    }
    EXPECT_NEAR(r.density[v], density, 1e-12);
  }
}

TEST(LabelSwopSegmentation, TheVariationIsTheLargestDifferenceOverTheNrBall)
{
  // N(v) by breadth-first balls of 3 rings, against the segmentation's (nr dilations of the 1-ring max and min).
  const test::Mesh mesh = test::icosphere(3);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<double> level(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    const auto p = mesh.positions.row(static_cast<Eigen::Index>(v));
    level[v] = std::sin(5.0 * p(0)) + p(1) * p(2) * 3.0;
  }
  SegmentationOptions options;
  options.numberOfRings = 3;
  options.sigma = 0.2;
  const SegmentationResult r = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  const SparseRows ring = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  for (std::size_t v = 0; v < n; v += 5)
  {
    std::vector<int> hops(n, -1);
    std::vector<std::int32_t> front{ static_cast<std::int32_t>(v) };
    hops[v] = 0;
    double variation = 0.0;
    for (std::size_t head = 0; head < front.size(); ++head)
    {
      const std::int32_t u = front[head];
      variation = std::max(variation, std::abs(level[v] - level[u]));
      for (std::int64_t e = ring.rowStart[u]; e < ring.rowStart[u + 1] && hops[u] < 3; ++e)
      {
        if (hops[ring.column[e]] < 0)
        {
          hops[ring.column[e]] = hops[u] + 1;
          front.push_back(ring.column[e]);
        }
      }
    }
    EXPECT_EQ(r.variation[v], variation) << v;
  }
}

TEST(LabelSwopSegmentation, FaceLabelsTakeTheMajorityAndTiesTheSmallerLabel)
{
  const std::vector<std::int32_t> vertex = { 0, 1, 1, 2, 3 };
  const std::vector<std::int64_t> offsets{ 0, 3, 6, 10 }, corners{ 0, 1, 2, 0, 3, 4, 0, 3, 1, 2 };
  const std::vector<std::int32_t> faces = majorityFaceLabels(offsets, corners, vertex);
  EXPECT_EQ(faces, (std::vector<std::int32_t>{ 1, 0, 1 })); // {0,1,1} → 1; {0,2,3} tie → 0; {0,2,1,1} → 1
}

TEST(LabelSwopSegmentation, RejectsBadOptions)
{
  const test::Mesh mesh = test::icosphere(1);
  const std::vector<double> level(static_cast<std::size_t>(mesh.positions.rows()), 1.0);
  SegmentationOptions options;
  options.sigma = 0.0;
  EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  options.sigma = 1.0;
  options.numberOfSegments = 0;
  EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  options.numberOfSegments = 2;
  EXPECT_THROW(
    labelSwopSegmentation(mesh.positions, mesh.triangles, std::vector<double>(3), options), std::invalid_argument);
  for (const double exponent : { -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    options.shortCutExponent = exponent;
    EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  }
  options.shortCutExponent = 0.0;
  for (const double factor : { -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    options.creaseFactor = factor;
    EXPECT_THROW(labelSwopSegmentation(mesh.positions, mesh.triangles, level, options), std::invalid_argument);
  }
}

TEST(LabelSwopSegmentation, AFlatSignatureGivesTheSegmentsAskedForByGeometry)
{
  // A constant level: every density is equal, one plateau, one exemplar. The n segments asked for come back, each
  // a connected, non-empty region cut by geometry, and the run says so.
  const test::Mesh mesh = test::icosphere(4); // 2562 vertices
  const std::vector<double> flat(static_cast<std::size_t>(mesh.positions.rows()), 0.25);
  lps::SegmentationOptions options;
  options.numberOfSegments = 6;
  options.sigma = 0.1;
  const lps::SegmentationResult result = lps::labelSwopSegmentation(mesh.positions, mesh.triangles, flat, options);
  EXPECT_EQ(result.exemplars, 1);
  EXPECT_EQ(result.segments, 6);
  EXPECT_EQ(result.geometricSegments, 5);
  std::map<std::int32_t, int> sizes;
  for (const std::int32_t l : result.vertexLabel)
  {
    ++sizes[l];
  }
  ASSERT_EQ(sizes.size(), 6u);
  EXPECT_EQ(sizes.begin()->first, 0);
  EXPECT_EQ(sizes.rbegin()->first, 5);
  for (const auto& [label, size] : sizes)
  {
    EXPECT_GT(size, 2562 / 20) << label; // halvings of halves: no sliver
  }
  // A plateau in a signature that is not flat elsewhere climbs as one: one label on it, and no extra exemplars.
  std::vector<double> stepped(flat);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    stepped[static_cast<std::size_t>(v)] = mesh.positions(v, 2) > 0.3 ? 0.25 : mesh.positions(v, 2);
  }
  options.numberOfSegments = 1;
  const lps::SegmentationResult one = lps::labelSwopSegmentation(mesh.positions, mesh.triangles, stepped, options);
  EXPECT_LT(one.exemplars, 50);
  EXPECT_EQ(one.geometricSegments, 0);
}

} // namespace
} // namespace lps
