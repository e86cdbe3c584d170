#include "SegmentationMetrics.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

namespace lps
{
namespace
{

using Labels = std::vector<std::int32_t>;

// planarGrid(2): vertex (x, y) is y*3 + x over [0, 2]²; cell (x, y) holds faces 2k (corners (x,y) (x+1,y)
// (x+1,y+1), below the diagonal) and 2k+1 (above it), k = 2y + x. All 8 faces have area 1/2, A = 4.
//   faces 0 1 | 2 3   bottom row (y = 0)
//   faces 4 5 | 6 7   top row (y = 1)
// Face centroids lie at distances √5/3 (faces 0 1 6 7), √8/3 (2 5) and √2/3 (3 4) from the centroid (1, 1), so
// the average radius is (4√5 + 2√8 + 2√2)/3 / 8 = (2√5 + 3√2)/12.
const double Radius = (2.0 * std::sqrt(5.0) + 3.0 * std::sqrt(2.0)) / 12.0;
const Labels Rows{ 0, 0, 0, 0, 1, 1, 1, 1 };
const Labels Columns{ 0, 0, 1, 1, 0, 0, 1, 1 };

void expectAllZero(const SegmentationScores& s)
{
  EXPECT_EQ(s.cutDiscrepancy, 0.0);
  EXPECT_EQ(s.cutDistanceComputedToTruth, 0.0);
  EXPECT_EQ(s.cutDistanceTruthToComputed, 0.0);
  EXPECT_EQ(s.hamming, 0.0);
  EXPECT_EQ(s.hammingRm, 0.0);
  EXPECT_EQ(s.hammingRf, 0.0);
  EXPECT_EQ(s.randIndexError, 0.0);
  EXPECT_EQ(s.globalConsistencyError, 0.0);
  EXPECT_EQ(s.localConsistencyError, 0.0);
}

TEST(SegmentationMetrics, AverageRadiusAndEdges)
{
  const test::Mesh grid = test::planarGrid(2);
  const SegmentationMesh mesh = prepareSegmentationMesh(grid.positions, grid.triangles);
  EXPECT_NEAR(mesh.averageRadius, Radius, 1e-15);
  EXPECT_DOUBLE_EQ(mesh.totalArea, 4.0);
  EXPECT_EQ(mesh.edgeLengths.size(), 16u); // 12 grid edges + 4 diagonals
}

TEST(SegmentationMetrics, ZeroAgainstItselfAndARelabelledCopy)
{
  const test::Mesh sphere = test::icosphere(2);
  const SegmentationMesh mesh = prepareSegmentationMesh(sphere.positions, sphere.triangles);
  Labels labels(mesh.faceCount);
  Labels relabelled(mesh.faceCount);
  for (Eigen::Index f = 0; f < sphere.triangles.rows(); ++f)
  {
    // Octants of the sphere by the face's first corner; the copy uses other, non-contiguous ids.
    const auto p = sphere.positions.row(sphere.triangles(f, 0));
    labels[f] = (p.x() > 0) + 2 * (p.y() > 0) + 4 * (p.z() > 0);
    relabelled[f] = 1000 - 97 * labels[f];
  }
  expectAllZero(compareSegmentations(mesh, labels, labels));
  expectAllZero(compareSegmentations(mesh, labels, relabelled));
  expectAllZero(compareSegmentations(mesh, relabelled, labels));
  // Neither segmentation cut: the one-segment labelling agrees with itself.
  expectAllZero(compareSegmentations(mesh, Labels(mesh.faceCount, 3), Labels(mesh.faceCount, 8)));
}

TEST(SegmentationMetrics, HandComputedColumnsAgainstRows)
{
  const test::Mesh grid = test::planarGrid(2);
  const SegmentationScores s = compareSegmentations(grid.positions, grid.triangles, Columns, Rows);
  // Contingency (faces): every cell holds 2 faces (area 1).
  // Hamming: each row segment (area 2) overlaps its best column by 1 → D_H = 1 + 1 = 2 both ways, Rm = Rf = 1/2.
  EXPECT_DOUBLE_EQ(s.hammingRm, 0.5);
  EXPECT_DOUBLE_EQ(s.hammingRf, 0.5);
  EXPECT_DOUBLE_EQ(s.hamming, 0.5);
  // 1 − RI = (ΣC(4,2)·2 + ΣC(4,2)·2 − 2·4·C(2,2)) / C(8,2) = (12 + 12 − 8) / 28 = 4/7.
  EXPECT_NEAR(s.randIndexError, 4.0 / 7.0, 1e-15);
  // E = 1 − 2/4 = 1/2 for every face in both directions: GCE = LCE = 1/2.
  EXPECT_DOUBLE_EQ(s.globalConsistencyError, 0.5);
  EXPECT_DOUBLE_EQ(s.localConsistencyError, 0.5);
  // Cut vertices: columns {(1,0) (1,1) (1,2)}, rows {(0,1) (1,1) (2,1)}. From (1,0) and (1,2) the nearest row cut
  // vertex is (1,1), one unit edge away (the diagonals to (0,1), (2,1) are √2); likewise for (0,1), (2,1).
  // Both directional means are 2/3, pooled (2 + 2)/6 = 2/3.
  EXPECT_NEAR(s.cutDistanceComputedToTruth, 2.0 / 3.0 / Radius, 1e-14);
  EXPECT_NEAR(s.cutDistanceTruthToComputed, 2.0 / 3.0 / Radius, 1e-14);
  EXPECT_NEAR(s.cutDiscrepancy, 2.0 / 3.0 / Radius, 1e-14);
}

TEST(SegmentationMetrics, HandComputedRefinement)
{
  const test::Mesh grid = test::planarGrid(2);
  // The computed segmentation splits the bottom row in two (ids need not be contiguous).
  const Labels computed{ 5, 5, 9, 9, 2, 2, 2, 2 };
  const SegmentationScores s = compareSegmentations(grid.positions, grid.triangles, computed, Rows);
  // Rm: bottom (area 2) best overlaps {0,1} or {2,3} by 1 → 1; top fully inside {4..7} → 0. Rm = 1/4.
  // Rf: every computed segment lies inside one row → 0.
  EXPECT_DOUBLE_EQ(s.hammingRm, 0.25);
  EXPECT_DOUBLE_EQ(s.hammingRf, 0.0);
  EXPECT_DOUBLE_EQ(s.hamming, 0.125);
  // 1 − RI = ((1 + 1 + 6) + (6 + 6) − 2(1 + 1 + 6)) / 28 = 4/28.
  EXPECT_NEAR(s.randIndexError, 1.0 / 7.0, 1e-15);
  // A refinement: E(S1,S2,f) = 0 for every face, so GCE = LCE = 0 (E(S2,S1) sums to 2 on the bottom row).
  EXPECT_DOUBLE_EQ(s.globalConsistencyError, 0.0);
  EXPECT_DOUBLE_EQ(s.localConsistencyError, 0.0);
  // Computed cut {(0,1) (1,1) (2,1) (1,0)}: only (1,0) is off the row cut, 1 away → DCD(S1⇒S2) = 1/4,
  // DCD(S2⇒S1) = 0, pooled 1/7 (the paper's sum of means would be 1/4).
  EXPECT_NEAR(s.cutDistanceComputedToTruth, 0.25 / Radius, 1e-14);
  EXPECT_DOUBLE_EQ(s.cutDistanceTruthToComputed, 0.0);
  EXPECT_NEAR(s.cutDiscrepancy, 1.0 / 7.0 / Radius, 1e-14);
  // Swapping the roles swaps Rm/Rf and the directional cut distances and keeps the symmetric scores.
  const SegmentationScores t = compareSegmentations(grid.positions, grid.triangles, Rows, computed);
  EXPECT_DOUBLE_EQ(t.hammingRm, s.hammingRf);
  EXPECT_DOUBLE_EQ(t.hammingRf, s.hammingRm);
  EXPECT_DOUBLE_EQ(t.hamming, s.hamming);
  EXPECT_DOUBLE_EQ(t.randIndexError, s.randIndexError);
  EXPECT_DOUBLE_EQ(t.globalConsistencyError, s.globalConsistencyError);
  EXPECT_DOUBLE_EQ(t.localConsistencyError, s.localConsistencyError);
  EXPECT_DOUBLE_EQ(t.cutDiscrepancy, s.cutDiscrepancy);
  EXPECT_DOUBLE_EQ(t.cutDistanceComputedToTruth, s.cutDistanceTruthToComputed);
}

TEST(SegmentationMetrics, SymmetricScoresOnAJitteredMesh)
{
  const test::Mesh grid = test::planarGrid(8, 0.3);
  const SegmentationMesh mesh = prepareSegmentationMesh(grid.positions, grid.triangles);
  Labels a(mesh.faceCount), b(mesh.faceCount);
  for (std::size_t f = 0; f < mesh.faceCount; ++f)
  {
    a[f] = static_cast<std::int32_t>((f * 7) % 5 == 0 ? 1 : f / 40);
    b[f] = static_cast<std::int32_t>((f / 16) % 3);
  }
  const SegmentationScores ab = compareSegmentations(mesh, a, b);
  const SegmentationScores ba = compareSegmentations(mesh, b, a);
  EXPECT_NEAR(ab.randIndexError, ba.randIndexError, 1e-15);
  EXPECT_NEAR(ab.globalConsistencyError, ba.globalConsistencyError, 1e-15);
  EXPECT_NEAR(ab.localConsistencyError, ba.localConsistencyError, 1e-15);
  EXPECT_NEAR(ab.hamming, ba.hamming, 1e-15);
  EXPECT_NEAR(ab.cutDiscrepancy, ba.cutDiscrepancy, 1e-14);
  EXPECT_NEAR(ab.hammingRm, ba.hammingRf, 1e-15);
  EXPECT_GT(ab.cutDiscrepancy, 0.0);
  EXPECT_GT(ab.randIndexError, 0.0);
  EXPECT_LE(ab.localConsistencyError, ab.globalConsistencyError + 1e-15); // a per-face min never exceeds it
}

TEST(SegmentationMetrics, TablesMatchBruteForceDefinitions)
{
  // The contingency-table formulas against the definitions evaluated face by face and pair by pair.
  const test::Mesh sphere = test::icosphere(1);
  const SegmentationMesh mesh = prepareSegmentationMesh(sphere.positions, sphere.triangles);
  const std::size_t n = mesh.faceCount;
  Labels a(n), b(n);
  for (std::size_t f = 0; f < n; ++f)
  {
    a[f] = static_cast<std::int32_t>((f * 37 + 11) % 7) * 3; // non-contiguous ids
    b[f] = static_cast<std::int32_t>((f * f + 5) % 4);
  }
  const SegmentationScores s = compareSegmentations(mesh, a, b);
  double disagreeing = 0.0, pairCount = 0.0;
  double sum12 = 0.0, sum21 = 0.0, sumMin = 0.0;
  for (std::size_t f = 0; f < n; ++f)
  {
    double inA = 0.0, inB = 0.0, inBoth = 0.0;
    for (std::size_t g = 0; g < n; ++g)
    {
      inA += a[g] == a[f];
      inB += b[g] == b[f];
      inBoth += a[g] == a[f] && b[g] == b[f];
      if (g > f)
      {
        disagreeing += (a[g] == a[f]) != (b[g] == b[f]);
        pairCount += 1.0;
      }
    }
    const double e12 = (inA - inBoth) / inA, e21 = (inB - inBoth) / inB;
    sum12 += e12;
    sum21 += e21;
    sumMin += std::min(e12, e21);
  }
  EXPECT_NEAR(s.randIndexError, disagreeing / pairCount, 1e-14);
  EXPECT_NEAR(s.globalConsistencyError, std::min(sum12, sum21) / n, 1e-14);
  EXPECT_NEAR(s.localConsistencyError, sumMin / n, 1e-14);
  // Hamming by areas: for each truth segment, its area outside the computed segment it overlaps most.
  double missed = 0.0;
  for (std::int32_t j = 0; j < 4; ++j)
  {
    double segmentArea = 0.0, best = 0.0;
    for (std::int32_t i = 0; i < 21; i += 3)
    {
      double overlap = 0.0;
      for (std::size_t f = 0; f < n; ++f)
      {
        overlap += (a[f] == i && b[f] == j) ? mesh.faceAreas[f] : 0.0;
      }
      best = std::max(best, overlap);
      segmentArea += overlap;
    }
    missed += segmentArea - best;
  }
  EXPECT_NEAR(s.hammingRm, missed / mesh.totalArea, 1e-14);
}

TEST(SegmentationMetrics, TrivialBaselines)
{
  const test::Mesh grid = test::planarGrid(2);
  const SegmentationMesh mesh = prepareSegmentationMesh(grid.positions, grid.triangles);
  // One segment: every truth segment lies inside it → Rm = 0; D_H(S2⇒S1) = A − max row area = 2 → Rf = 1/2.
  // 1 − RI = (C(8,2) + 12 − 2·12) / 28 = 16/28. GCE = LCE = 0 (the truth refines it). CD undefined (no cut).
  const SegmentationScores one = compareSegmentations(mesh, Labels(8, 0), Rows);
  EXPECT_DOUBLE_EQ(one.hammingRm, 0.0);
  EXPECT_DOUBLE_EQ(one.hammingRf, 0.5);
  EXPECT_NEAR(one.randIndexError, 4.0 / 7.0, 1e-15);
  EXPECT_DOUBLE_EQ(one.globalConsistencyError, 0.0);
  EXPECT_DOUBLE_EQ(one.localConsistencyError, 0.0);
  EXPECT_TRUE(std::isnan(one.cutDiscrepancy));
  // One segment per face: Rf = 0; each row keeps one face (1/2) of its area 2 → Rm = (1.5 + 1.5)/4 = 3/4.
  // 1 − RI = (0 + 12 − 0)/28 = 3/7. Cut vertices: the ends of the 8 interior edges, all vertices but the corners
  // (2,0) and (0,2) which touch no interior edge; of these 7, the 4 off the middle row are 1 away from it:
  // DCD(S1⇒S2) = 4/7, DCD(S2⇒S1) = 0, pooled 4/(7 + 3).
  Labels faces(8);
  std::iota(faces.begin(), faces.end(), 0);
  const SegmentationScores every = compareSegmentations(mesh, faces, Rows);
  EXPECT_DOUBLE_EQ(every.hammingRm, 0.75);
  EXPECT_DOUBLE_EQ(every.hammingRf, 0.0);
  EXPECT_NEAR(every.randIndexError, 3.0 / 7.0, 1e-15);
  EXPECT_DOUBLE_EQ(every.globalConsistencyError, 0.0);
  EXPECT_DOUBLE_EQ(every.localConsistencyError, 0.0);
  EXPECT_NEAR(every.cutDistanceComputedToTruth, 4.0 / 7.0 / Radius, 1e-14);
  EXPECT_NEAR(every.cutDiscrepancy, 0.4 / Radius, 1e-14);
}

TEST(SegmentationMetrics, AveragesOverTruthsSkippingUndefinedCuts)
{
  const test::Mesh grid = test::planarGrid(2);
  const SegmentationMesh mesh = prepareSegmentationMesh(grid.positions, grid.triangles);
  const SegmentationScores vsRows = compareSegmentations(mesh, Columns, Rows);
  const SegmentationScores vsSelf = compareSegmentations(mesh, Columns, Columns);
  const SegmentationScores vsOne = compareSegmentations(mesh, Columns, Labels(8, 4));
  const SegmentationScores mean = evaluateSegmentation(mesh, Columns, { Rows, Columns, Labels(8, 4) });
  EXPECT_NEAR(mean.randIndexError, (vsRows.randIndexError + vsSelf.randIndexError + vsOne.randIndexError) / 3, 1e-15);
  EXPECT_NEAR(mean.hammingRm, (vsRows.hammingRm + vsOne.hammingRm) / 3, 1e-15);
  EXPECT_NEAR(mean.cutDiscrepancy, (vsRows.cutDiscrepancy + 0.0) / 2, 1e-15); // the one-segment truth is skipped
  EXPECT_TRUE(std::isnan(evaluateSegmentation(mesh, Labels(8, 0), { Rows }).cutDiscrepancy));
  EXPECT_THROW(evaluateSegmentation(mesh, Columns, {}), std::invalid_argument);
}

TEST(SegmentationMetrics, RejectsBadInput)
{
  const test::Mesh grid = test::planarGrid(2);
  EXPECT_THROW(compareSegmentations(grid.positions, grid.triangles, Labels(7, 0), Rows), std::invalid_argument);
  EXPECT_THROW(compareSegmentations(grid.positions, grid.triangles, Rows, Labels(9, 0)), std::invalid_argument);
  EXPECT_THROW(compareSegmentations(grid.positions, grid.triangles, Labels{ 0, 0, 0, -1, 0, 0, 0, 0 }, Rows),
    std::invalid_argument);
  EXPECT_THROW(prepareSegmentationMesh(grid.positions, Triangles(0, 3)), std::invalid_argument);
  Triangles bad = grid.triangles;
  bad(3, 1) = 9;
  EXPECT_THROW(prepareSegmentationMesh(grid.positions, bad), std::invalid_argument);
  Points flat = grid.positions;
  flat.col(0).setZero();
  flat.col(1).setZero();
  EXPECT_THROW(prepareSegmentationMesh(flat, grid.triangles), std::invalid_argument);
  try
  {
    compareSegmentations(grid.positions, grid.triangles, Labels(7, 0), Rows);
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("labels 7 faces but the mesh has 8"), std::string::npos);
  }
}

} // namespace
} // namespace lps
