#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"

#include "ConnectedSegments.h"
#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace
{

/// The bundled cup (PSB model 21) with its signature; computed once for all tests.
vtkPolyData* cupWithSignature()
{
  static vtkSmartPointer<vtkPolyData> cup = [] {
    auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    signature->RobustOff(); // the paper's mode (Robust is the default)
    signature->SetInputData(readBundled("psb_cup_21.off"));
    signature->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(signature->GetOutput());
    return copy;
  }();
  return cup;
}

std::vector<int> readSeg(const std::string& name)
{
  std::ifstream in(std::string(LPS_TEST_DATA) + "/" + name);
  std::vector<int> labels;
  for (int label; in >> label;)
  {
    labels.push_back(label);
  }
  return labels;
}

TEST(vtkLabelSwopSegmentation, TheCupsHandleComesApartFromItsBody)
{
  vtkPolyData* cup = cupWithSignature();
  const vtkMTimeType inputTime = cup->GetMTime();
  const int inputArrays = cup->GetPointData()->GetNumberOfArrays();
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  segmentation->SetInputData(cup);
  segmentation->SetNumberOfSegments(2); // defaults: level 7, 3 rings, Minima exemplars, Ward merge, both part cues
  segmentation->Update();
  vtkPolyData* out = segmentation->GetOutput();
  vtkDataArray* faces = out->GetCellData()->GetArray("SegmentId");
  ASSERT_NE(faces, nullptr);
  ASSERT_EQ(faces->GetNumberOfTuples(), 30396);
  // The human segmentation 21_0: body and handle. Each of ours must sit inside one of its segments.
  const std::vector<int> human = readSeg("psb_cup_21_0.seg");
  ASSERT_EQ(human.size(), 30396u);
  std::map<std::pair<int, int>, int> overlap;
  std::map<int, int> humanSize;
  for (vtkIdType f = 0; f < faces->GetNumberOfTuples(); ++f)
  {
    ++overlap[{ static_cast<int>(faces->GetTuple1(f)), human[f] }];
    ++humanSize[human[f]];
  }
  const int handle =
    humanSize.begin()->second < humanSize.rbegin()->second ? humanSize.begin()->first : humanSize.rbegin()->first;
  // Label 1 is our smaller segment; at least 85% of the human handle must be in it, and 85% of it in the handle.
  const int handleInOurs = overlap[{ 1, handle }];
  int ours = 0;
  for (const auto& [key, count] : overlap)
  {
    ours += key.first == 1 ? count : 0;
  }
  EXPECT_GT(handleInOurs, 0.85 * humanSize[handle]) << handleInOurs << " of " << humanSize[handle];
  EXPECT_GT(handleInOurs, 0.85 * ours) << handleInOurs << " of " << ours;
  // Input untouched, its arrays passed through, the σ used reported.
  EXPECT_EQ(cup->GetMTime(), inputTime);
  EXPECT_EQ(cup->GetPointData()->GetNumberOfArrays(), inputArrays);
  EXPECT_NE(out->GetPointData()->GetArray("LPS"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("SegmentId"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("LocalVariation"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("Density"), nullptr);
  ASSERT_NE(out->GetFieldData()->GetArray("SegmentationSigma"), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray("SegmentationSigma")->GetTuple1(0),
    cup->GetFieldData()->GetArray("LPSSigma")->GetTuple1(0));
  EXPECT_STREQ(out->GetCellData()->GetScalars()->GetName(), "SegmentId");
}

TEST(vtkLabelSwopSegmentation, BothReadingsAndBothMergesGiveNContiguousLabels)
{
  vtkPolyData* cup = cupWithSignature();
  for (const int exemplars :
    { vtkLabelSwopSegmentation::EXEMPLARS_AT_MAXIMA, vtkLabelSwopSegmentation::EXEMPLARS_AT_MINIMA })
  {
    for (const int merge :
      { vtkLabelSwopSegmentation::MERGE_BY_BOUNDARY_DENSITY, vtkLabelSwopSegmentation::MERGE_BY_SIGNATURE_WARD })
    {
      auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
      segmentation->SetInputData(cup);
      segmentation->SetNumberOfSegments(5);
      segmentation->SetExemplarMode(exemplars);
      segmentation->SetMergeCriterion(merge);
      segmentation->Update();
      vtkDataArray* points = segmentation->GetOutput()->GetPointData()->GetArray("SegmentId");
      ASSERT_NE(points, nullptr);
      std::vector<int> sizes(5, 0);
      for (vtkIdType i = 0; i < points->GetNumberOfTuples(); ++i)
      {
        const int label = static_cast<int>(points->GetTuple1(i));
        ASSERT_GE(label, 0);
        ASSERT_LT(label, 5);
        ++sizes[label];
      }
      for (int k = 1; k < 5; ++k)
      {
        EXPECT_GE(sizes[k - 1], sizes[k]) << "labels ordered by size";
        EXPECT_GT(sizes[k], 0);
      }
    }
  }
}

TEST(vtkLabelSwopSegmentation, EverySegmentIsOneEdgeConnectedPieceAndThePointsFollowTheCells)
{
  vtkPolyData* cup = cupWithSignature();
  for (const double creaseWeight : { 0.0, 3.0 })
  {
    auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
    segmentation->SetInputData(cup);
    segmentation->SetNumberOfSegments(8);
    segmentation->SetCreaseWeight(creaseWeight);
    segmentation->Update();
    vtkPolyData* out = segmentation->GetOutput();
    vtkDataArray* cells = out->GetCellData()->GetArray("SegmentId");
    vtkDataArray* points = out->GetPointData()->GetArray("SegmentId");
    ASSERT_NE(cells, nullptr);
    ASSERT_NE(points, nullptr);
    std::vector<std::int64_t> offsets{ 0 }, corners;
    std::vector<std::int32_t> faceLabel;
    for (vtkIdType f = 0; f < out->GetNumberOfPolys(); ++f)
    {
      vtkIdType size;
      const vtkIdType* ids;
      out->GetPolys()->GetCellAtId(f, size, ids);
      corners.insert(corners.end(), ids, ids + size);
      offsets.push_back(static_cast<std::int64_t>(corners.size()));
      faceLabel.push_back(static_cast<std::int32_t>(cells->GetTuple1(f)));
    }
    EXPECT_EQ(lps::countSegmentIslands(offsets, corners, out->GetNumberOfPoints(), faceLabel), 0u) << creaseWeight;
    EXPECT_EQ(std::set<std::int32_t>(faceLabel.begin(), faceLabel.end()).size(), 8u) << creaseWeight;
    std::vector<std::int32_t> vertexLabel(static_cast<std::size_t>(out->GetNumberOfPoints()), -1);
    vertexLabel = lps::majorityVertexLabels(offsets, corners, faceLabel, vertexLabel);
    for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
    {
      ASSERT_EQ(static_cast<std::int32_t>(points->GetTuple1(v)), vertexLabel[v]) << "point " << v;
    }
  }
}

TEST(vtkLabelSwopSegmentation, VertexAndLineCellsTakeTheirPointsMajorityAndLeaveThePolygonsAsTheyAre)
{
  vtkPolyData* cup = cupWithSignature();
  const auto segment = [](vtkPolyData* input) {
    auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
    segmentation->SetInputData(input);
    segmentation->SetNumberOfSegments(4);
    segmentation->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(segmentation->GetOutput());
    return copy;
  };
  const auto polygonsOnly = segment(cup);
  auto mixed = vtkSmartPointer<vtkPolyData>::New();
  mixed->DeepCopy(cup);
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType v = 0; v < 10; ++v)
  {
    verts->InsertNextCell(1, &v);
  }
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType line[3] = { 0, 500, 1000 };
  lines->InsertNextCell(3, line);
  mixed->SetVerts(verts);
  mixed->SetLines(lines);
  const auto withOthers = segment(mixed);
  vtkDataArray* points = withOthers->GetPointData()->GetArray("SegmentId");
  vtkDataArray* cells = withOthers->GetCellData()->GetArray("SegmentId");
  vtkDataArray* polygonCells = polygonsOnly->GetCellData()->GetArray("SegmentId");
  ASSERT_NE(points, nullptr);
  ASSERT_NE(cells, nullptr);
  ASSERT_EQ(cells->GetNumberOfTuples(), polygonCells->GetNumberOfTuples() + 11);
  for (vtkIdType v = 0; v < withOthers->GetNumberOfPoints(); ++v)
  {
    ASSERT_EQ(points->GetTuple1(v), polygonsOnly->GetPointData()->GetArray("SegmentId")->GetTuple1(v)) << v;
  }
  for (vtkIdType f = 0; f < polygonCells->GetNumberOfTuples(); ++f) // cells: verts, lines, then the polygons
  {
    ASSERT_EQ(cells->GetTuple1(11 + f), polygonCells->GetTuple1(f)) << "polygon " << f;
  }
  for (vtkIdType v = 0; v < 10; ++v)
  {
    EXPECT_EQ(cells->GetTuple1(v), points->GetTuple1(v)) << "vertex cell " << v;
  }
  std::map<int, int> votes; // the line: its corners' majority, ties to the smallest label
  for (const vtkIdType corner : line)
  {
    ++votes[static_cast<int>(points->GetTuple1(corner))];
  }
  int majority = votes.begin()->first;
  for (const auto& [label, count] : votes)
  {
    majority = count > votes[majority] ? label : majority;
  }
  EXPECT_EQ(static_cast<int>(cells->GetTuple1(10)), majority);
}

TEST(vtkLabelSwopSegmentation, BoundarySmoothingBringsTheHandleCutCloserToTheHumanOne)
{
  // The cup's handle meets the body at a concave crease; the human segmentation 21_0 cuts there. Measured: 643
  // faces on the other side of the human cut without the smoothing, 285 with the defaults.
  vtkPolyData* cup = cupWithSignature();
  const std::vector<int> human = readSeg("psb_cup_21_0.seg");
  const auto facesCutOtherwise = [&](double reach, bool connect) {
    auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
    segmentation->SetInputData(cup);
    segmentation->SetNumberOfSegments(2);
    segmentation->SetBoundaryReach(reach);
    segmentation->SetConnectSegments(connect);
    segmentation->Update();
    vtkDataArray* faces = segmentation->GetOutput()->GetCellData()->GetArray("SegmentId");
    EXPECT_NE(faces, nullptr);
    int same = 0, swapped = 0;
    for (vtkIdType f = 0; faces && f < faces->GetNumberOfTuples(); ++f)
    {
      const int ours = static_cast<int>(faces->GetTuple1(f));
      same += ours != human[f];
      swapped += ours != 1 - human[f];
    }
    return std::min(same, swapped);
  };
  const int before = facesCutOtherwise(0.0, true);
  const int after = facesCutOtherwise(0.16, true);
  EXPECT_LT(after, 0.8 * before) << after << " faces on the other side of the human cut, " << before << " without";
  EXPECT_LT(facesCutOtherwise(0.16, false), 0.8 * before) << "also with the islands kept";
}

TEST(vtkLabelSwopSegmentation, SigmaZeroTakesTheSignaturesSigma)
{
  vtkPolyData* cup = cupWithSignature();
  auto byDefault = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  byDefault->SetInputData(cup);
  byDefault->Update();
  auto explicitSigma = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  explicitSigma->SetInputData(cup);
  explicitSigma->SetSigma(cup->GetFieldData()->GetArray("LPSSigma")->GetTuple1(0));
  explicitSigma->Update();
  vtkDataArray* a = byDefault->GetOutput()->GetPointData()->GetArray("Density");
  vtkDataArray* b = explicitSigma->GetOutput()->GetPointData()->GetArray("Density");
  for (vtkIdType i = 0; i < a->GetNumberOfTuples(); i += 101)
  {
    ASSERT_EQ(a->GetTuple1(i), b->GetTuple1(i));
  }
  explicitSigma->SetSigma(3.0 * cup->GetFieldData()->GetArray("LPSSigma")->GetTuple1(0));
  explicitSigma->Update();
  b = explicitSigma->GetOutput()->GetPointData()->GetArray("Density");
  EXPECT_NE(a->GetTuple1(100), b->GetTuple1(100)); // and the property does re-execute
}

TEST(vtkLabelSwopSegmentation, ThreadedAndSequentialRunsAgreeExactly)
{
  vtkPolyData* cup = cupWithSignature();
  std::vector<std::vector<double>> runs;
  for (const char* backend : { "Sequential", "STDThread" })
  {
    vtkSMPTools::SetBackend(backend);
    vtkSMPTools::Initialize(2);
    auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
    segmentation->SetInputData(cup);
    segmentation->SetNumberOfSegments(4);
    segmentation->Update();
    vtkDataArray* density = segmentation->GetOutput()->GetPointData()->GetArray("Density");
    vtkDataArray* labels = segmentation->GetOutput()->GetCellData()->GetArray("SegmentId");
    runs.emplace_back();
    for (vtkIdType i = 0; i < density->GetNumberOfTuples(); ++i)
    {
      runs.back().push_back(density->GetTuple1(i));
    }
    for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
    {
      runs.back().push_back(labels->GetTuple1(i));
    }
  }
  vtkSMPTools::SetBackend("Sequential");
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(vtkLabelSwopSegmentation, CellStorageOf32Or64BitsGivesTheSameLabels)
{
  // 64-bit polygon storage (VTK's default) is read in place, 32-bit storage copied: the labels must agree.
  vtkPolyData* cup = cupWithSignature();
  ASSERT_TRUE(cup->GetPolys()->IsStorage64Bit());
  auto narrow = vtkSmartPointer<vtkPolyData>::New();
  narrow->DeepCopy(cup);
  ASSERT_TRUE(narrow->GetPolys()->ConvertTo32BitStorage());
  std::vector<std::vector<int>> runs;
  for (vtkPolyData* mesh : { cup, narrow.Get() })
  {
    auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
    segmentation->SetInputData(mesh);
    segmentation->SetNumberOfSegments(3);
    segmentation->Update();
    vtkDataArray* cells = segmentation->GetOutput()->GetCellData()->GetArray("SegmentId");
    vtkDataArray* points = segmentation->GetOutput()->GetPointData()->GetArray("SegmentId");
    ASSERT_NE(cells, nullptr);
    ASSERT_NE(points, nullptr);
    runs.emplace_back();
    for (vtkDataArray* labels : { cells, points })
    {
      for (vtkIdType i = 0; i < labels->GetNumberOfTuples(); ++i)
      {
        runs.back().push_back(static_cast<int>(labels->GetTuple1(i)));
      }
    }
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(std::set<int>(runs[0].begin(), runs[0].end()).size(), 3u);
  EXPECT_FALSE(narrow->GetPolys()->IsStorage64Bit()) << "the input is never modified";
}

TEST(vtkLabelSwopSegmentation, BadInputsAndParametersFailWithAClearMessage)
{
  vtkPolyData* cup = cupWithSignature();
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  MessageCatcher messages(segmentation);
  segmentation->SetInputData(readBundled("sphere.off")); // no LPS
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("apply Laplacian Pyramid Signature first"));
  EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);

  segmentation->SetInputData(cup);
  for (const int level : { 0, 31 })
  {
    segmentation->SetLevel(level);
    segmentation->Update();
    EXPECT_TRUE(messages.errorContains("Level is " + std::to_string(level)));
    EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
  }
  segmentation->SetLevel(15);
  for (const int segments : { 0, -3 })
  {
    segmentation->SetNumberOfSegments(segments);
    segmentation->Update();
    EXPECT_TRUE(messages.errorContains("NumberOfSegments is " + std::to_string(segments)));
  }
  segmentation->SetNumberOfSegments(2);
  segmentation->SetNumberOfRings(-1);
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("NumberOfRings is -1"));
  segmentation->SetNumberOfRings(3);
  segmentation->SetSigma(std::nan(""));
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("Sigma is nan"));
  segmentation->SetSigma(0.0);
  // The merge's three weights: each refuses a negative, NaN or infinite value by name, then takes its default again.
  using Setter = void (vtkLabelSwopSegmentation::*)(double);
  const std::tuple<const char*, Setter, double> weights[] = {
    { "CreaseWeight", &vtkLabelSwopSegmentation::SetCreaseWeight, vtkLabelSwopSegmentation::DefaultCreaseWeight },
    { "CreaseFactor", &vtkLabelSwopSegmentation::SetCreaseFactor, vtkLabelSwopSegmentation::DefaultCreaseFactor },
    { "ShortCutExponent", &vtkLabelSwopSegmentation::SetShortCutExponent,
      vtkLabelSwopSegmentation::DefaultShortCutExponent },
  };
  for (const auto& [name, set, fallback] : weights)
  {
    for (const double value : { -1.0, std::nan(""), HUGE_VAL })
    {
      (segmentation.Get()->*set)(value);
      segmentation->Update();
      EXPECT_TRUE(messages.errorContains(name)) << name << " " << value;
      EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
    }
    (segmentation.Get()->*set)(fallback);
  }
  EXPECT_EQ(segmentation->GetMaximumLimbs(), vtkLabelSwopSegmentation::DefaultMaximumLimbs);
  for (const int limbs : { -1, 64 })
  {
    segmentation->SetMaximumLimbs(limbs);
    segmentation->Update();
    EXPECT_TRUE(messages.errorContains("MaximumLimbs is " + std::to_string(limbs))) << limbs;
    EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
  }
  segmentation->SetMaximumLimbs(vtkLabelSwopSegmentation::DefaultMaximumLimbs);
  for (const double reach : { -0.1, 1.5, std::nan("") })
  {
    segmentation->SetBoundaryReach(reach);
    segmentation->Update();
    EXPECT_TRUE(messages.errorContains("BoundaryReach is")) << reach;
    EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
  }
  segmentation->SetBoundaryReach(0.16);
  for (const double smoothness : { 0.0, -2.0, HUGE_VAL, std::nan("") })
  {
    segmentation->SetBoundarySmoothness(smoothness);
    segmentation->Update();
    EXPECT_TRUE(messages.errorContains("BoundarySmoothness")) << smoothness;
    EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
  }
  segmentation->SetBoundarySmoothness(2.0);
  segmentation->SetSigma(0.0);

  // More segments than points.
  auto small = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  small->RobustOff(); // the paper's mode (Robust is the default)
  small->SetInputData(readBundled("cube.off"));
  small->Update();
  segmentation->SetInputData(small->GetOutput());
  segmentation->SetNumberOfSegments(9);
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("only 8 points"));
  EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);

  // NaN in the chosen level.
  auto poisoned = vtkSmartPointer<vtkPolyData>::New();
  poisoned->DeepCopy(cup);
  poisoned->GetPointData()->GetArray("LPS")->SetComponent(7, 14, std::nan(""));
  segmentation->SetInputData(poisoned);
  segmentation->SetNumberOfSegments(2);
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("not finite at point 7"));

  // A wrong-sized signature array.
  auto truncated = vtkSmartPointer<vtkPolyData>::New();
  truncated->DeepCopy(cup);
  truncated->GetPointData()->GetArray("LPS")->SetNumberOfTuples(100);
  segmentation->SetInputData(truncated);
  segmentation->Update();
  EXPECT_TRUE(messages.errorContains("apply Laplacian Pyramid Signature first"));

  // Empty input: a warning and an empty output, not an error.
  const std::size_t errors = messages.Errors.size();
  segmentation->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  segmentation->Update();
  EXPECT_EQ(messages.Errors.size(), errors);
  EXPECT_EQ(segmentation->GetOutput()->GetNumberOfPoints(), 0);
}

} // namespace

namespace
{
TEST(vtkLabelSwopSegmentation, KeepsTheMeshsOperatorsForAnotherNAndGivesTheFreshRunsLabels)
{
  vtkPolyData* cup = cupWithSignature();
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  segmentation->SetInputData(cup);
  segmentation->SetNumberOfSegments(2);
  segmentation->Update();
  EXPECT_FALSE(segmentation->GetReusedOperators());
  segmentation->SetNumberOfSegments(4);
  segmentation->SetNumberOfRings(2);
  segmentation->Update();
  EXPECT_TRUE(segmentation->GetReusedOperators());
  auto fresh = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  fresh->SetInputData(cup);
  fresh->SetNumberOfSegments(4);
  fresh->SetNumberOfRings(2);
  fresh->Update();
  EXPECT_FALSE(fresh->GetReusedOperators());
  vtkDataArray* kept = segmentation->GetOutput()->GetCellData()->GetArray("SegmentId");
  vtkDataArray* built = fresh->GetOutput()->GetCellData()->GetArray("SegmentId");
  ASSERT_EQ(kept->GetNumberOfTuples(), built->GetNumberOfTuples());
  for (vtkIdType f = 0; f < kept->GetNumberOfTuples(); ++f)
  {
    ASSERT_EQ(kept->GetTuple1(f), built->GetTuple1(f)) << "face " << f;
  }
}
} // namespace
