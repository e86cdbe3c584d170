#include "ConnectedSegments.h"
#include "LabelSwopSegmentation.h"
#include "LaplacianPyramidSignature.h"
#include "OffFormat.h"
#include "PolygonTriangulation.h"

#include "SyntheticMeshes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace lps
{
namespace
{

/// The triangles of a mesh as polygon lists.
void polygonsOf(const Triangles& triangles, std::vector<std::int64_t>& offsets, std::vector<std::int64_t>& corners)
{
  offsets.assign(1, 0);
  corners.clear();
  for (Eigen::Index t = 0; t < triangles.rows(); ++t)
  {
    corners.insert(corners.end(), { triangles(t, 0), triangles(t, 1), triangles(t, 2) });
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
  }
}

/// A grid's triangles by cell: the two triangles of cell (i, j) are 2 (i · cells + j) and the next one.
std::vector<std::int32_t> cellLabels(int cells, const std::function<std::int32_t(int, int)>& labelOfCell)
{
  std::vector<std::int32_t> labels;
  for (int i = 0; i < cells; ++i)
  {
    for (int j = 0; j < cells; ++j)
    {
      labels.insert(labels.end(), 2, labelOfCell(i, j));
    }
  }
  return labels;
}

class ConnectedSegmentsOnAGrid : public ::testing::Test
{
protected:
  void SetUp() override
  {
    this->mesh = test::planarGrid(Cells);
    polygonsOf(this->mesh.triangles, this->offsets, this->corners);
    ASSERT_EQ(this->offsets.size() - 1, static_cast<std::size_t>(2 * Cells * Cells)) << "two triangles per cell";
  }
  /// The grid renumbered: faces reversed and each rotated, vertices numbered backwards with the ids of the original
  /// numbering (ids), the labels following their faces.
  struct Renumbered
  {
    std::vector<std::int64_t> offsets{ 0 }, corners, ids;
    Points positions;
    std::vector<std::int32_t> labels;
  };
  Renumbered renumbered(const std::vector<std::int32_t>& labels) const
  {
    const std::size_t faces = labels.size(), n = static_cast<std::size_t>(this->mesh.positions.rows());
    Renumbered out;
    out.ids.resize(n);
    out.positions.resize(this->mesh.positions.rows(), 3);
    for (std::size_t v = 0; v < n; ++v)
    {
      out.positions.row(n - 1 - v) = this->mesh.positions.row(v);
      out.ids[n - 1 - v] = static_cast<std::int64_t>(v);
    }
    for (std::size_t f = faces; f-- > 0;)
    {
      for (int k : { 1, 2, 0 })
      {
        out.corners.push_back(static_cast<std::int64_t>(n - 1) - this->corners[3 * f + k]);
      }
      out.offsets.push_back(static_cast<std::int64_t>(out.corners.size()));
      out.labels.push_back(labels[f]);
    }
    return out;
  }
  static constexpr int Cells = 12;
  test::Mesh mesh;
  std::vector<std::int64_t> offsets, corners;
};

TEST_F(ConnectedSegmentsOnAGrid, IslandsJoinTheSegmentAroundThemAndTheLabelsStay)
{
  // Left half 0, right half 1; islands: a 2×2 block of 0 inside 1, a single cell of 1 inside 0, a cell of 2 inside 1
  // apart from label 2's own large block at the bottom right.
  const std::vector<std::int32_t> labels = cellLabels(Cells, [](int i, int j) {
    if (i >= 3 && i <= 4 && j >= 8 && j <= 9)
    {
      return 0;
    }
    if (i == 6 && j == 2)
    {
      return 1;
    }
    if ((i == 2 && j == 7) || (i >= 9 && j >= 9))
    {
      return 2;
    }
    return j < 6 ? 0 : 1;
  });
  ASSERT_EQ(countSegmentIslands(this->offsets, this->corners, this->mesh.positions.rows(), labels), 3u);
  const std::vector<std::int32_t> connected =
    connectSegments(this->offsets, this->corners, this->mesh.positions, labels);
  EXPECT_EQ(countSegmentIslands(this->offsets, this->corners, this->mesh.positions.rows(), connected), 0u);
  EXPECT_EQ(std::set<std::int32_t>(connected.begin(), connected.end()), (std::set<std::int32_t>{ 0, 1, 2 }));
  const auto cellLabel = [&](int i, int j) { return connected[2 * (i * Cells + j)]; };
  EXPECT_EQ(cellLabel(3, 8), 1) << "the block of 0 inside 1 joins 1";
  EXPECT_EQ(cellLabel(6, 2), 0) << "the cell of 1 inside 0 joins 0";
  EXPECT_EQ(cellLabel(2, 7), 1) << "the cell of 2 inside 1 joins 1";
  EXPECT_EQ(cellLabel(10, 10), 2) << "label 2's largest piece keeps its label";
  EXPECT_EQ(cellLabel(0, 0), 0);
  EXPECT_EQ(cellLabel(0, 11), 1);
}

TEST_F(ConnectedSegmentsOnAGrid, AnIslandJoinsTheNeighbourOfLongestCommonBoundary)
{
  // Columns 0..5 label 0, 6..11 label 1; an island of label 2 spans columns 4..6 (two cells in 0, one in 1): it
  // shares more boundary with 0. Label 2's own piece sits in the bottom row.
  const std::vector<std::int32_t> labels = cellLabels(Cells, [](int i, int j) {
    if (i == 5 && j >= 4 && j <= 6)
    {
      return 2;
    }
    if (i == Cells - 1)
    {
      return 2;
    }
    return j < 6 ? 0 : 1;
  });
  const std::vector<std::int32_t> connected =
    connectSegments(this->offsets, this->corners, this->mesh.positions, labels);
  EXPECT_EQ(connected[2 * (5 * Cells + 5)], 0);
  EXPECT_EQ(connected[2 * (5 * Cells + 6)], 0);
  EXPECT_EQ(countSegmentIslands(this->offsets, this->corners, this->mesh.positions.rows(), connected), 0u);
}

TEST_F(ConnectedSegmentsOnAGrid, TheResultDoesNotDependOnTheOrderOfFacesOrVertices)
{
  const std::vector<std::int32_t> labels = cellLabels(Cells, [](int i, int j) { return (i * 7 + j * 3) % 5 == 0; });
  const std::vector<std::int32_t> reference =
    connectSegments(this->offsets, this->corners, this->mesh.positions, labels);
  // Faces reversed and each rotated; vertices renumbered backwards, with the ids of the original numbering.
  const std::size_t faces = labels.size();
  const Renumbered other = this->renumbered(labels);
  const std::vector<std::int32_t> result =
    connectSegments(other.offsets, other.corners, other.positions, other.labels, other.ids);
  for (std::size_t f = 0; f < faces; ++f)
  {
    ASSERT_EQ(result[faces - 1 - f], reference[f]) << "face " << f;
  }
}

TEST_F(ConnectedSegmentsOnAGrid, ConnectedLabelsComeBackAsTheyAreAndOneIslandIsFound)
{
  // Three connected labels (left, top right, bottom right) come back unchanged; a label whose two pieces touch only
  // at a corner (a diagonal pair of cells) is two pieces: the smaller joins a neighbour.
  const std::vector<std::int32_t> connected =
    cellLabels(Cells, [](int i, int j) { return i < 6 ? 0 : (j < 6 ? 1 : 2); });
  EXPECT_EQ(connectSegments(this->offsets, this->corners, this->mesh.positions, connected), connected);
  const std::vector<std::int32_t> cornerTouch =
    cellLabels(Cells, [](int i, int j) { return (i == 3 && j == 3) || (i == 4 && j == 4) ? 1 : 0; });
  const std::size_t n = static_cast<std::size_t>(this->mesh.positions.rows());
  const std::size_t pieces = countSegmentIslands(this->offsets, this->corners, n, cornerTouch);
  const std::vector<std::int32_t> result =
    connectSegments(this->offsets, this->corners, this->mesh.positions, cornerTouch);
  EXPECT_EQ(pieces, 1u);
  EXPECT_EQ(countSegmentIslands(this->offsets, this->corners, n, result), 0u);
  EXPECT_NE(result, cornerTouch);
}

TEST_F(ConnectedSegmentsOnAGrid, EmptyLabelsAreFilledByHalvingTheLargestSegment)
{
  // Labels 0 (the left 9 columns) and 3 (the right 3); 1 and 2 hold no face. Label 0 (216 faces) is halved into 0
  // and 1, then the larger of those or 3 again for 2: four labels with faces, each one edge-connected piece.
  const std::vector<std::int32_t> labels = cellLabels(Cells, [](int i, int) { return i < 9 ? 0 : 3; });
  std::vector<std::int32_t> filled = labels;
  const std::size_t n = static_cast<std::size_t>(this->mesh.positions.rows());
  EXPECT_EQ(fillEmptySegments(this->offsets, this->corners, n, filled, 4), 2);
  std::map<std::int32_t, int> count;
  for (const std::int32_t label : filled)
  {
    ++count[label];
  }
  ASSERT_EQ(count.size(), 4u);
  EXPECT_EQ(count[3], 72) << "the label that was not the largest keeps its faces";
  EXPECT_EQ(count[0] + count[1] + count[2], 216);
  for (const auto& [label, faces] : count)
  {
    EXPECT_GT(faces, 20) << "halves, not slivers: label " << label;
  }
  EXPECT_EQ(countSegmentIslands(this->offsets, this->corners, n, filled), 0u);
  // Nothing to fill: unchanged, and a label ≥ wanted is kept.
  std::vector<std::int32_t> again = filled;
  EXPECT_EQ(fillEmptySegments(this->offsets, this->corners, n, again, 4), 0);
  EXPECT_EQ(again, filled);
  EXPECT_EQ(fillEmptySegments(this->offsets, this->corners, n, again, 2), 0);
  EXPECT_EQ(again, filled);
  // The faces renumbered backwards and rotated, the vertices renumbered with their old ids: the same halves.
  const std::size_t faces = labels.size();
  Renumbered other = this->renumbered(labels);
  EXPECT_EQ(fillEmptySegments(other.offsets, other.corners, n, other.labels, 4, other.ids), 2);
  for (std::size_t f = 0; f < faces; ++f)
  {
    ASSERT_EQ(other.labels[faces - 1 - f], filled[f]) << "face " << f;
  }
  // Label 0 in two pieces, a cell at the corner (its first faces by corner ids) and the rows from 3 on: the large
  // piece is halved, not the small one.
  std::vector<std::int32_t> island =
    cellLabels(Cells, [](int i, int j) { return (i == 0 && j == 0) || i >= 3 ? 0 : 3; });
  EXPECT_EQ(fillEmptySegments(this->offsets, this->corners, n, island, 2), 1);
  EXPECT_GT(std::count(island.begin(), island.end(), 1), 40);
  EXPECT_EQ(std::count(island.begin(), island.end(), 0) + std::count(island.begin(), island.end(), 1), 2 + 2 * 9 * 12);
  // More labels wanted than faces: as many as there are faces; bad input throws.
  const std::vector<std::int64_t> pairOffsets{ 0, 3, 6 }, pairCorners{ 0, 1, 2, 1, 3, 2 };
  std::vector<std::int32_t> two{ 0, 0 };
  EXPECT_EQ(fillEmptySegments(pairOffsets, pairCorners, 4, two, 5), 1);
  EXPECT_EQ(two, (std::vector<std::int32_t>{ 1, 0 })) << "b, the face farthest from a, takes the new label";
  std::vector<std::int32_t> negative{ -1, 0 };
  EXPECT_THROW(fillEmptySegments(pairOffsets, pairCorners, 4, negative, 2), std::invalid_argument);
  std::vector<std::int32_t> short_{ 0 };
  EXPECT_THROW(fillEmptySegments(pairOffsets, pairCorners, 4, short_, 2), std::invalid_argument);
}

TEST(ConnectedSegments, AComponentWithoutNeighboursTakesANewLabel)
{
  // Two separate triangles, both labelled 0: the smaller one cannot join anything.
  Points positions(6, 3);
  positions << 0, 0, 0, 2, 0, 0, 0, 2, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0;
  const std::vector<std::int64_t> offsets{ 0, 3, 6 }, corners{ 0, 1, 2, 3, 4, 5 };
  EXPECT_EQ(connectSegments(offsets, corners, positions, { 0, 0 }), (std::vector<std::int32_t>{ 0, 1 }));
  EXPECT_EQ(countSegmentIslands(offsets, corners, 6, { 0, 0 }), 1u);
  std::vector<std::int32_t> faceLabel{ 0, 0 }, vertexLabel(6, 0);
  connectSegmentLabels(offsets, corners, positions, faceLabel, vertexLabel);
  EXPECT_EQ(faceLabel, (std::vector<std::int32_t>{ 0, 1 }));
  EXPECT_EQ(vertexLabel, (std::vector<std::int32_t>{ 0, 0, 0, 1, 1, 1 }));
}

TEST(ConnectedSegments, VertexLabelsFollowTheMajorityOfTheirPolygons)
{
  // A fan of four triangles around vertex 0: three labelled 1, one 0; vertex 5 is on no polygon.
  const std::vector<std::int64_t> offsets{ 0, 3, 6, 9, 12 }, corners{ 0, 1, 2, 0, 2, 3, 0, 3, 4, 0, 4, 1 };
  const std::vector<std::int32_t> labels = majorityVertexLabels(offsets, corners, { 1, 1, 0, 1 }, { 7, 7, 7, 7, 7, 7 });
  EXPECT_EQ(labels, (std::vector<std::int32_t>{ 1, 1, 1, 0, 0, 7 })) << "ties (vertices 3 and 4) to the smaller";
}

TEST(ConnectedSegments, RenumberedVertexLabelsStillFollowTheirPolygons)
{
  // A 6 × 2 grid: faces left of x = 2 labelled 0 (the smaller part), the rest 1. The renumbering by size swaps the
  // two; the vertices on x = 2, tied between both sides, must then take the smaller new number (the larger part).
  const test::Mesh grid = test::planarGrid(6);
  std::vector<std::int64_t> offsets{ 0 }, corners;
  std::vector<std::int32_t> faceLabel;
  for (Eigen::Index f = 0; f < grid.triangles.rows(); ++f)
  {
    double x = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      corners.push_back(grid.triangles(f, k));
      x += grid.positions(grid.triangles(f, k), 0) / 3.0;
    }
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
    faceLabel.push_back(x < 2.0 ? 0 : 1);
  }
  std::vector<std::int32_t> vertexLabel(static_cast<std::size_t>(grid.positions.rows()), 0);
  connectSegmentLabels(offsets, corners, grid.positions, faceLabel, vertexLabel);
  EXPECT_EQ(vertexLabel, majorityVertexLabels(offsets, corners, faceLabel, vertexLabel));
  const auto larger = std::count(vertexLabel.begin(), vertexLabel.end(), 0);
  EXPECT_GT(larger, std::count(vertexLabel.begin(), vertexLabel.end(), 1));
  for (Eigen::Index v = 0; v < grid.positions.rows(); ++v)
  {
    const double x = grid.positions(v, 0);
    EXPECT_EQ(vertexLabel[v], x < 1.5 ? 1 : x > 2.5 ? 0 : vertexLabel[v]) << "vertex at x = " << x;
  }
}

TEST(ConnectedSegments, BadInputsThrow)
{
  Points positions(3, 3);
  positions << 0, 0, 0, 1, 0, 0, 0, 1, 0;
  const std::vector<std::int64_t> offsets{ 0, 3 }, corners{ 0, 1, 2 };
  EXPECT_THROW(connectSegments(offsets, corners, positions, {}), std::invalid_argument) << "labels ≠ faces";
  EXPECT_THROW(connectSegments(offsets, corners, positions, { -1 }), std::invalid_argument) << "negative label";
  EXPECT_THROW(connectSegments(offsets, std::vector<std::int64_t>{ 0, 1, 3 }, positions, { 0 }), std::invalid_argument)
    << "corner 3";
  EXPECT_THROW(connectSegments(std::vector<std::int64_t>{ 0, 4 }, corners, positions, { 0 }), std::invalid_argument)
    << "offsets";
  EXPECT_THROW(connectSegments(offsets, corners, positions, { 0 }, { 0, 1 }), std::invalid_argument) << "ids";
  std::vector<std::int32_t> faceLabel{ 0 }, vertexLabel{ 0, 0 };
  EXPECT_THROW(connectSegmentLabels(offsets, corners, positions, faceLabel, vertexLabel), std::invalid_argument);
  EXPECT_TRUE(connectSegments({}, {}, Points(0, 3), {}).empty()) << "no faces, no labels";
}

/// Every bundled OFF mesh, segmented with the defaults into 2..8 segments: each segment one edge-connected piece of
/// faces after connectSegmentLabels, the segment count the climb's and merge's.
TEST(ConnectedSegments, EverySegmentOfEveryBundledMeshIsOnePiece)
{
  int meshes = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LPS_TEST_DATA))
  {
    if (entry.path().extension() != ".off")
    {
      continue;
    }
    std::ifstream in(entry.path());
    const OffMesh off = parseOff(in);
    Points positions(static_cast<Eigen::Index>(off.points.size() / 3), 3);
    std::copy(off.points.begin(), off.points.end(), positions.data());
    const Triangles triangles = fanTriangulate(off.faceOffsets, off.faceIndices);
    SignatureOptions signatureOptions;
    signatureOptions.numberOfLevels = 15;
    const SignatureResult signature = computeLaplacianPyramidSignature(positions, triangles, signatureOptions);
    std::vector<double> level(static_cast<std::size_t>(positions.rows()));
    for (std::size_t v = 0; v < level.size(); ++v)
    {
      level[v] = signature.signature[v * 15 + 14];
    }
    for (const int n : { 2, 4, 8 })
    {
      SegmentationOptions options;
      options.numberOfSegments = n;
      options.sigma = signature.sigma;
      const SegmentationResult result = labelSwopSegmentation(positions, triangles, level, options);
      std::vector<std::int32_t> vertexLabel = result.vertexLabel;
      std::vector<std::int32_t> faceLabel = majorityFaceLabels(off.faceOffsets, off.faceIndices, vertexLabel);
      const std::set<std::int32_t> before(faceLabel.begin(), faceLabel.end());
      connectSegmentLabels(off.faceOffsets, off.faceIndices, positions, faceLabel, vertexLabel);
      EXPECT_EQ(countSegmentIslands(off.faceOffsets, off.faceIndices, positions.rows(), faceLabel), 0u)
        << entry.path().filename() << " n = " << n;
      EXPECT_EQ(std::set<std::int32_t>(faceLabel.begin(), faceLabel.end()).size(), before.size())
        << entry.path().filename() << " n = " << n << ": no label lost or added";
    }
    ++meshes;
  }
  EXPECT_GE(meshes, 7);
}

} // namespace
} // namespace lps
