#include "vtkLaplacianPyramidSignature.h"
#include "vtkOFFMeshReader.h"

#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace
{

vtkSmartPointer<vtkPolyData> run(vtkLaplacianPyramidSignature* filter, vtkPolyData* input)
{
  filter->SetInputData(input);
  filter->Update();
  return filter->GetOutput();
}

/// A bumpy plane of quads (vtkPlaneSource) and the same surface with each quad fanned into (0,1,2), (0,2,3).
std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>> bumpyQuadsAndTriangles()
{
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  plane->SetResolution(12, 12);
  plane->Update();
  auto quads = vtkSmartPointer<vtkPolyData>::New();
  quads->DeepCopy(plane->GetOutput());
  for (vtkIdType i = 0; i < quads->GetNumberOfPoints(); ++i)
  {
    double p[3];
    quads->GetPoint(i, p);
    p[2] = 0.1 * std::sin(7 * p[0]) * std::cos(5 * p[1]);
    quads->GetPoints()->SetPoint(i, p);
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  vtkIdType size;
  const vtkIdType* ids;
  for (quads->GetPolys()->InitTraversal(); quads->GetPolys()->GetNextCell(size, ids);)
  {
    const vtkIdType a[3] = { ids[0], ids[1], ids[2] };
    const vtkIdType b[3] = { ids[0], ids[2], ids[3] };
    triangles->InsertNextCell(3, a);
    triangles->InsertNextCell(3, b);
  }
  auto fanned = vtkSmartPointer<vtkPolyData>::New();
  fanned->SetPoints(quads->GetPoints());
  fanned->SetPolys(triangles);
  return { quads, fanned };
}

TEST(vtkLaplacianPyramidSignature, OutputArraysHaveTheRightNamesAndSizes)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(7);
  filter->OutputDeltaCoordinatesOn();
  vtkPolyData* out = run(filter, bunny);
  vtkDataArray* lps = out->GetPointData()->GetArray("LPS");
  ASSERT_NE(lps, nullptr);
  EXPECT_TRUE(lps->IsA("vtkDoubleArray"));
  EXPECT_EQ(lps->GetNumberOfComponents(), 7);
  EXPECT_EQ(lps->GetNumberOfTuples(), 1839);
  EXPECT_STREQ(lps->GetComponentName(0), "S1");
  vtkDataArray* delta = out->GetPointData()->GetArray("LPSDelta");
  ASSERT_NE(delta, nullptr);
  EXPECT_EQ(delta->GetNumberOfComponents(), 21);
  for (vtkIdType i = 0; i < 1839; i += 97)
  {
    const double d[3] = { delta->GetComponent(i, 9), delta->GetComponent(i, 10), delta->GetComponent(i, 11) };
    EXPECT_NEAR(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), lps->GetComponent(i, 3), 1e-15);
  }
  vtkDataArray* sigma = out->GetFieldData()->GetArray("LPSSigma");
  ASSERT_NE(sigma, nullptr);
  const double sigma1 = sigma->GetTuple1(0);
  EXPECT_GT(sigma1, 0.0);
  EXPECT_EQ(out->GetNumberOfCells(), bunny->GetNumberOfCells());

  filter->SetSigmaFactor(2.0);
  filter->OutputDeltaCoordinatesOff();
  vtkPolyData* twice = run(filter, bunny);
  EXPECT_NEAR(twice->GetFieldData()->GetArray("LPSSigma")->GetTuple1(0), 2.0 * sigma1, 1e-15);
  EXPECT_EQ(twice->GetPointData()->GetArray("LPSDelta"), nullptr);
}

TEST(vtkLaplacianPyramidSignature, PassesInputArraysThroughAndNeverModifiesTheInput)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled("teapot_npm.off");
  auto temperature = vtkSmartPointer<vtkDoubleArray>::New();
  temperature->SetName("Temperature");
  temperature->SetNumberOfTuples(mesh->GetNumberOfPoints());
  temperature->Fill(3.5);
  mesh->GetPointData()->AddArray(temperature);
  auto material = vtkSmartPointer<vtkIntArray>::New();
  material->SetName("Material");
  material->SetNumberOfTuples(mesh->GetNumberOfCells());
  material->Fill(2);
  mesh->GetCellData()->AddArray(material);
  const vtkMTimeType before = mesh->GetMTime();
  double firstPoint[3];
  mesh->GetPoint(0, firstPoint);

  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();

  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(4);
  vtkPolyData* out = run(filter, mesh);
  EXPECT_NE(out->GetPointData()->GetArray("Temperature"), nullptr);
  EXPECT_NE(out->GetCellData()->GetArray("Material"), nullptr);
  EXPECT_NE(out->GetPointData()->GetArray("LPS"), nullptr);
  EXPECT_EQ(mesh->GetPointData()->GetArray("LPS"), nullptr);
  EXPECT_EQ(mesh->GetFieldData()->GetArray("LPSSigma"), nullptr);
  EXPECT_EQ(mesh->GetMTime(), before);
  double after[3];
  mesh->GetPoint(0, after);
  EXPECT_EQ(after[0], firstPoint[0]);
  EXPECT_EQ(mesh->GetPointData()->GetNumberOfArrays(), 1);
}

TEST(vtkLaplacianPyramidSignature, QuadsAreFannedIntoTrianglesAndKeptInTheOutput)
{
  auto [quads, fanned] = bumpyQuadsAndTriangles();
  auto a = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  a->RobustOff(); // the paper's mode (Robust is the default)
  auto b = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  b->RobustOff(); // the paper's mode (Robust is the default)
  a->SetNumberOfLevels(5);
  b->SetNumberOfLevels(5);
  vtkPolyData* fromQuads = run(a, quads);
  vtkPolyData* fromTriangles = run(b, fanned);
  EXPECT_EQ(fromQuads->GetNumberOfCells(), 144);
  EXPECT_EQ(fromQuads->GetCellType(0), VTK_QUAD);
  vtkDataArray* s1 = fromQuads->GetPointData()->GetArray("LPS");
  vtkDataArray* s2 = fromTriangles->GetPointData()->GetArray("LPS");
  double largest = 0.0;
  for (vtkIdType i = 0; i < s1->GetNumberOfTuples(); ++i)
  {
    for (int k = 0; k < 5; ++k)
    {
      EXPECT_EQ(s1->GetComponent(i, k), s2->GetComponent(i, k));
      largest = std::max(largest, s1->GetComponent(i, k));
    }
  }
  EXPECT_GT(largest, 0.0);
}

TEST(vtkLaplacianPyramidSignature, EmptyAndLineOnlyInputsGiveEmptyOutputWithAWarning)
{
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  MessageCatcher messages(filter);
  vtkPolyData* out = run(filter, vtkSmartPointer<vtkPolyData>::New());
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages.warningContains("0 points and 0 cells"));

  auto lines = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(0, 0, 0);
  points->InsertNextPoint(1, 0, 0);
  lines->SetPoints(points);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType segment[2] = { 0, 1 };
  cells->InsertNextCell(2, segment);
  lines->SetLines(cells);
  out = run(filter, lines);
  EXPECT_EQ(out->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages.warningContains("Ignoring 1 line"));
  EXPECT_TRUE(messages.warningContains("no polygons"));
  EXPECT_TRUE(messages.Errors.empty());
}

TEST(vtkLaplacianPyramidSignature, LinesBesideTrianglesAreIgnoredWithAWarning)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled("sphere.off");
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType segment[2] = { 0, 1 };
  cells->InsertNextCell(2, segment);
  mesh->SetLines(cells);
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  MessageCatcher messages(filter);
  vtkPolyData* out = run(filter, mesh);
  EXPECT_TRUE(messages.warningContains("Ignoring 1 line"));
  EXPECT_EQ(out->GetNumberOfLines(), 1);
  ASSERT_NE(out->GetPointData()->GetArray("LPS"), nullptr);
}

TEST(vtkLaplacianPyramidSignature, BadParametersAndNaNGiveClearErrors)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled("sphere.off");
  struct Case
  {
    void (*set)(vtkLaplacianPyramidSignature*);
    const char* message;
  };
  const Case cases[] = {
    { [](vtkLaplacianPyramidSignature* f) { f->SetNumberOfLevels(0); }, "NumberOfLevels is 0" },
    { [](vtkLaplacianPyramidSignature* f) { f->SetSigmaFactor(-1.0); }, "SigmaFactor is -1" },
    { [](vtkLaplacianPyramidSignature* f) { f->SetSigma(std::nan("")); }, "Sigma is nan" },
    { [](vtkLaplacianPyramidSignature* f) { f->SetGaussianWeights(5); }, "GaussianWeights is 5" },
    { [](vtkLaplacianPyramidSignature* f) { f->SetLaplacianWeights(-1); }, "LaplacianWeights is -1" },
    { [](vtkLaplacianPyramidSignature* f) { f->SetScaleNormalization(9); }, "ScaleNormalization is 9" },
  };
  for (const Case& c : cases)
  {
    auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    filter->RobustOff(); // the paper's mode (Robust is the default)
    MessageCatcher messages(filter);
    c.set(filter);
    vtkPolyData* out = run(filter, mesh);
    EXPECT_TRUE(messages.errorContains(c.message)) << c.message;
    EXPECT_EQ(out->GetNumberOfPoints(), 0);
  }
  auto withNan = vtkSmartPointer<vtkPolyData>::New();
  withNan->DeepCopy(mesh);
  withNan->GetPoints()->SetPoint(5, std::nan(""), 0, 0);
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  MessageCatcher messages(filter);
  EXPECT_EQ(run(filter, withNan)->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages.errorContains("NaN"));
}

TEST(vtkLaplacianPyramidSignature, ThreadedAndSequentialRunsAgreeExactly)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(6);
  vtkSMPTools::SetBackend("Sequential");
  auto sequential = vtkSmartPointer<vtkDoubleArray>::New();
  sequential->DeepCopy(run(filter, bunny)->GetPointData()->GetArray("LPS"));
  vtkSMPTools::SetBackend("STDThread");
  vtkSMPTools::Initialize(2);
  // A new filter: the first one would reuse its G, built on one thread.
  auto threadedFilter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  threadedFilter->RobustOff(); // the paper's mode (Robust is the default)
  threadedFilter->SetNumberOfLevels(6);
  vtkDataArray* threaded = run(threadedFilter, bunny)->GetPointData()->GetArray("LPS");
  EXPECT_FALSE(threadedFilter->GetReusedOperators());
  for (vtkIdType i = 0; i < sequential->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(sequential->GetValue(i), threaded->GetComponent(i / 6, i % 6));
  }
  vtkSMPTools::SetBackend("Sequential");
}

/// Every value of the named point array of a fresh filter's output, set up by `set`.
std::vector<double> freshValues(
  vtkPolyData* input, const char* name, const std::function<void(vtkLaplacianPyramidSignature*)>& set)
{
  auto fresh = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  fresh->RobustOff(); // the paper's mode (Robust is the default)
  set(fresh);
  vtkDataArray* array = run(fresh, input)->GetPointData()->GetArray(name);
  std::vector<double> values(static_cast<std::size_t>(array->GetNumberOfValues()));
  for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
  {
    values[i] = array->GetComponent(i / array->GetNumberOfComponents(), i % array->GetNumberOfComponents());
  }
  return values;
}

TEST(vtkLaplacianPyramidSignature, KeepsItsOperatorsWhenOnlyLevelOptionsChange)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(10);
  run(filter, bunny);
  EXPECT_FALSE(filter->GetReusedOperators());
  const double firstBuild = filter->GetOperatorBuildSeconds();
  EXPECT_GT(firstBuild, 0.0);

  // Each change re-executes the filter (MTime) and reuses G; the result is a fresh filter's, bit for bit.
  const std::vector<std::pair<const char*, std::function<void(vtkLaplacianPyramidSignature*)>>> changes = {
    { "levels 6", [](vtkLaplacianPyramidSignature* f) { f->SetNumberOfLevels(6); } },
    { "normalization", [](vtkLaplacianPyramidSignature* f) { f->SetScaleNormalizationToSqrtArea(); } },
    { "delta", [](vtkLaplacianPyramidSignature* f) { f->OutputDeltaCoordinatesOn(); } },
    { "fixed Laplacian", [](vtkLaplacianPyramidSignature* f) { f->SetLaplacianWeightsToFixed(); } },
  };
  std::vector<std::function<void(vtkLaplacianPyramidSignature*)>> applied;
  for (const auto& [what, change] : changes)
  {
    const vtkMTimeType before = filter->GetOutput()->GetMTime();
    change(filter);
    applied.push_back(change);
    vtkPolyData* out = run(filter, bunny);
    EXPECT_GT(out->GetMTime(), before) << what << ": not re-executed";
    EXPECT_TRUE(filter->GetReusedOperators()) << what;
    // What is left is the per-run set-up (the area, the fixed cotangents): microseconds against G's milliseconds.
    // Not asserted: a wall time under a loaded machine (make test -j, sanitizers) is no test; the flag is.
    std::cout << what << ": set-up " << filter->GetOperatorBuildSeconds() << " s, first build " << firstBuild << " s\n";
    const std::vector<double> expected = freshValues(bunny, "LPS", [&](vtkLaplacianPyramidSignature* f) {
      for (const auto& c : applied)
      {
        c(f);
      }
    });
    vtkDataArray* lps = out->GetPointData()->GetArray("LPS");
    ASSERT_EQ(static_cast<std::size_t>(lps->GetNumberOfValues()), expected.size()) << what;
    for (vtkIdType i = 0; i < lps->GetNumberOfValues(); ++i)
    {
      ASSERT_EQ(lps->GetComponent(i / lps->GetNumberOfComponents(), i % lps->GetNumberOfComponents()), expected[i])
        << what << " value " << i;
    }
  }
  // An Update with nothing changed does not execute at all.
  const vtkMTimeType before = filter->GetOutput()->GetMTime();
  run(filter, bunny);
  EXPECT_EQ(filter->GetOutput()->GetMTime(), before);
}

TEST(vtkLaplacianPyramidSignature, RebuildsItsOperatorsWhenGeometryOrSigmaChange)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(3);
  run(filter, bunny);
  const std::vector<std::pair<const char*, std::function<void()>>> changes = {
    { "points modified", [&] { bunny->GetPoints()->Modified(); } },
    { "a point moved",
      [&] {
        double p[3];
        bunny->GetPoint(0, p);
        bunny->GetPoints()->SetPoint(0, p[0] + 1e-3, p[1], p[2]);
        bunny->GetPoints()->Modified();
      } },
    { "point array edited in place", [&] { bunny->GetPoints()->GetData()->Modified(); } },
    { "cells modified", [&] { bunny->GetPolys()->Modified(); } },
    { "connectivity edited in place", [&] { bunny->GetPolys()->GetConnectivityArray()->Modified(); } },
    { "Sigma", [&] { filter->SetSigma(0.01); } },
    { "SigmaFactor", [&] { filter->SetSigma(0.0), filter->SetSigmaFactor(1.5); } },
    { "Gaussian updated", [&] { filter->SetGaussianWeightsToUpdated(); } },
    { "another mesh", [&] { filter->SetInputData(readBundled("bunny_npm.off")); } },
  };
  for (const auto& [what, change] : changes)
  {
    change();
    filter->Update();
    EXPECT_FALSE(filter->GetReusedOperators()) << what;
    ASSERT_NE(filter->GetOutput()->GetPointData()->GetArray("LPS"), nullptr) << what;
  }
  // The point moved: the result is a fresh filter's on the moved mesh.
  filter->SetInputData(bunny);
  filter->SetGaussianWeightsToFixed();
  filter->Update();
  const std::vector<double> expected = freshValues(bunny, "LPS", [](vtkLaplacianPyramidSignature* f) {
    f->SetNumberOfLevels(3);
    f->SetSigmaFactor(1.5);
  });
  vtkDataArray* lps = filter->GetOutput()->GetPointData()->GetArray("LPS");
  for (vtkIdType i = 0; i < lps->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(lps->GetComponent(i / 3, i % 3), expected[i]) << i;
  }
  filter->ReleaseOperatorCache();
  filter->SetNumberOfLevels(2);
  filter->Update();
  EXPECT_FALSE(filter->GetReusedOperators());
}

TEST(vtkLaplacianPyramidSignature, AbortLeavesAnEmptyOutput)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  const AbortOnProgress probe(filter, 0.3);
  EXPECT_EQ(run(filter, bunny)->GetNumberOfPoints(), 0);
  EXPECT_TRUE(probe.Aborted);
}

TEST(vtkLaplacianPyramidSignature, WarnsBeforeARunThatWillTakeLong)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled("cube.off");
  vtkNew<vtkLaplacianPyramidSignature> filter;
  filter->SetRobust(false);
  filter->SetNumberOfLevels(1001); // past 1000 levels the estimate warns whatever the mesh
  filter->SetInputData(mesh);
  MessageCatcher messages(filter);
  filter->Update();
  EXPECT_TRUE(messages.Errors.empty());
  EXPECT_TRUE(messages.warningContains(
    "1001 levels on " + std::to_string(mesh->GetNumberOfPoints()) + " vertices will take about"));
  const double estimated1001 = filter->GetEstimatedLevelsSeconds();
  filter->SetNumberOfLevels(30);
  messages.Warnings.clear();
  filter->Update();
  EXPECT_TRUE(messages.Warnings.empty()) << messages.Warnings.front();
  // The estimate the warning used is kept: in proportion to the levels; none for a robust run.
  EXPECT_GT(filter->GetEstimatedLevelsSeconds(), 0.0);
  EXPECT_NEAR(estimated1001, filter->GetEstimatedLevelsSeconds() * 1001.0 / 30.0, 1e-12 * estimated1001);
  filter->SetRobust(true);
  filter->Update();
  EXPECT_EQ(filter->GetEstimatedLevelsSeconds(), 0.0);
}
} // namespace
