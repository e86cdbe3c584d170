#include "vtkContextSignature.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkSignatureMatcher.h"

#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace
{

/// The robust signature of mesh and, fed its output, the robust context: both filters, the context updated.
struct RobustPipeline
{
  vtkSmartPointer<vtkLaplacianPyramidSignature> signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  vtkSmartPointer<vtkContextSignature> context = vtkSmartPointer<vtkContextSignature>::New();

  explicit RobustPipeline(vtkPolyData* mesh)
  {
    this->signature->RobustOn();
    this->signature->SetInputData(mesh);
    this->context->RobustOn();
    this->context->SetInputConnection(this->signature->GetOutputPort());
    this->context->Update();
  }
};

vtkSmartPointer<vtkPolyData> robustContextOf(vtkPolyData* mesh)
{
  return RobustPipeline(mesh).context->GetOutput();
}

TEST(RobustSignatureFilters, ArraysKeepTheirNamesAndFieldDataRecordsTheScales)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  vtkSmartPointer<vtkPolyData> out = robustContextOf(bunny);
  ASSERT_EQ(out->GetNumberOfPoints(), bunny->GetNumberOfPoints());
  vtkDataArray* lpsArray = out->GetPointData()->GetArray("LPS");
  vtkDataArray* context = out->GetPointData()->GetArray("ContextLPS");
  ASSERT_NE(lpsArray, nullptr);
  ASSERT_NE(context, nullptr);
  EXPECT_EQ(lpsArray->GetNumberOfComponents(), 32); // 16 levels, a bulge and a hollow part each
  EXPECT_STREQ(lpsArray->GetComponentName(0), "S1+");
  EXPECT_STREQ(lpsArray->GetComponentName(1), "S1-");
  EXPECT_EQ(context->GetNumberOfComponents(), 34 * 11); // the signature and handedness, 10 scales
  EXPECT_EQ(context->GetDataType(), VTK_FLOAT);         // single precision: half the memory and file
  EXPECT_EQ(lpsArray->GetDataType(), VTK_DOUBLE);
  for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 97)
  {
    for (int k = 0; k < 32; ++k) // scale 0 is the signature itself, rounded to a float
    {
      EXPECT_EQ(context->GetComponent(i, k), static_cast<double>(static_cast<float>(lpsArray->GetComponent(i, k))));
    }
    EXPECT_EQ(std::min(context->GetComponent(i, 32), context->GetComponent(i, 33)), 0.0); // χ⁺ or χ⁻
  }
  EXPECT_EQ(out->GetFieldData()->GetArray("LPSRobust")->GetTuple1(0), 1.0);
  EXPECT_EQ(out->GetFieldData()->GetArray("LPSDiffusionTimes")->GetNumberOfTuples(), 16);
  EXPECT_EQ(out->GetFieldData()->GetArray("LPSDiffusionTimes")->GetTuple1(0), 1e-4);
  EXPECT_EQ(out->GetFieldData()->GetArray("ContextRobust")->GetTuple1(0), 1.0);
  EXPECT_EQ(out->GetFieldData()->GetArray("ContextDiffusionTime")->GetTuple1(0), 4e-3);
  EXPECT_EQ(out->GetFieldData()->GetArray("ContextBands")->GetTuple1(0), 1.0);
  EXPECT_EQ(out->GetFieldData()->GetArray("ContextCoarseSpacing")->GetTuple1(0), 0.015);
  EXPECT_EQ(out->GetFieldData()->GetArray("ContextHandedness")->GetTuple1(0), 1.0);
  for (vtkIdType i = 0; i < context->GetNumberOfValues(); ++i)
  {
    ASSERT_GE(context->GetVariantValue(i).ToDouble(), 0.0);
  }
  // The robust mode is the filters' default; the paper's (Robust off) adds none of the robust field data.
  auto defaults = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  EXPECT_TRUE(defaults->GetRobust());
  defaults->SetInputData(bunny);
  auto defaultContext = vtkSmartPointer<vtkContextSignature>::New();
  EXPECT_TRUE(defaultContext->GetRobust());
  defaultContext->SetInputConnection(defaults->GetOutputPort());
  defaultContext->Update();
  EXPECT_EQ(defaults->GetOutput()->GetFieldData()->GetArray("LPSRobust")->GetTuple1(0), 1.0);
  EXPECT_EQ(defaults->GetOutput()->GetPointData()->GetArray("LPS")->GetNumberOfComponents(), 32);
  EXPECT_EQ(defaultContext->GetOutput()->GetPointData()->GetArray("ContextLPS")->GetDataType(), VTK_FLOAT);
  auto paper = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  paper->RobustOff();
  paper->SetInputData(bunny);
  paper->Update();
  EXPECT_EQ(paper->GetOutput()->GetFieldData()->GetArray("LPSRobust"), nullptr);
  EXPECT_EQ(paper->GetOutput()->GetPointData()->GetArray("LPS")->GetNumberOfComponents(), 30);
  auto paperContext = vtkSmartPointer<vtkContextSignature>::New();
  paperContext->RobustOff();
  paperContext->SetInputConnection(paper->GetOutputPort());
  paperContext->Update();
  EXPECT_EQ(paperContext->GetOutput()->GetPointData()->GetArray("ContextLPS")->GetDataType(), VTK_DOUBLE);
}

TEST(RobustSignatureFilters, TwoResolutionsOfASphereGiveTheSameValues)
{
  // vtkSphereSource at two resolutions: its poles are vertices 0 and 1 in both.
  const auto sphere = [](int resolution) {
    auto source = vtkSmartPointer<vtkSphereSource>::New();
    source->SetThetaResolution(resolution);
    source->SetPhiResolution(resolution);
    source->Update();
    return vtkSmartPointer<vtkPolyData>(source->GetOutput());
  };
  vtkSmartPointer<vtkPolyData> coarse = robustContextOf(sphere(40)), fine = robustContextOf(sphere(80));
  vtkDataArray* a = coarse->GetPointData()->GetArray("ContextLPS");
  vtkDataArray* b = fine->GetPointData()->GetArray("ContextLPS");
  double difference = 0.0, norm = 0.0;
  for (int c = 0; c < a->GetNumberOfComponents(); ++c)
  {
    difference += std::pow(a->GetComponent(0, c) - b->GetComponent(0, c), 2);
    norm += std::pow(a->GetComponent(0, c), 2);
  }
  // Measured: 0.016 (relative L2 of ContextLPS at the pole, 40 against 80 segments); the default mode's differs
  // by 0.89 there, as its S_k scales with the squared edge length.
  EXPECT_LT(std::sqrt(difference / norm), 0.05);
}

TEST(RobustSignatureFilters, TheContextUsesTheSignaturesOperatorsWhileTheGeometryIsTheirs)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  const RobustPipeline pipeline(bunny);
  vtkLaplacianPyramidSignature* signature = pipeline.signature;
  vtkContextSignature* context = pipeline.context;
  EXPECT_FALSE(signature->GetReusedOperators()); // built on the first run
  EXPECT_TRUE(context->GetReusedRobustOperators());
  auto handedOver =
    vtkSmartPointer<vtkDataArray>::Take(context->GetOutput()->GetPointData()->GetArray("ContextLPS")->NewInstance());
  handedOver->DeepCopy(context->GetOutput()->GetPointData()->GetArray("ContextLPS"));

  // The same signature in a new data object (a copy does not carry the operators): built again, the same values.
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->ShallowCopy(signature->GetOutput());
  auto alone = vtkSmartPointer<vtkContextSignature>::New();
  alone->RobustOn();
  alone->SetInputData(copy);
  alone->Update();
  EXPECT_FALSE(alone->GetReusedRobustOperators());
  vtkDataArray* built = alone->GetOutput()->GetPointData()->GetArray("ContextLPS");
  ASSERT_EQ(built->GetNumberOfValues(), handedOver->GetNumberOfValues());
  for (vtkIdType i = 0; i < built->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(built->GetVariantValue(i).ToDouble(), handedOver->GetVariantValue(i).ToDouble()) << "value " << i;
  }

  // A re-run with a changed parameter keeps the signature's own operators, and hands them on again.
  signature->SetRobustDiffusionFactor(2e-4);
  context->Update();
  EXPECT_TRUE(signature->GetReusedOperators());
  EXPECT_TRUE(context->GetReusedRobustOperators());

  // Moved points: the attached operators no longer describe the geometry, so both filters build new ones.
  auto moved = vtkSmartPointer<vtkPolyData>::New();
  moved->DeepCopy(bunny);
  signature->SetInputData(moved);
  context->Update();
  EXPECT_FALSE(signature->GetReusedOperators());
  moved->GetPoints()->SetPoint(0, 0.5, 0.5, 0.5);
  moved->GetPoints()->Modified();
  context->Update(); // the input changed: the signature re-runs on it, with fresh operators it hands on
  EXPECT_FALSE(signature->GetReusedOperators());
  EXPECT_TRUE(context->GetReusedRobustOperators());
  // New points put into the signature's output behind its back: the context, re-run alone, sees geometry the
  // attached operators were not built on.
  auto edited = vtkSmartPointer<vtkPoints>::New();
  edited->DeepCopy(signature->GetOutput()->GetPoints());
  edited->SetPoint(1, 0.25, 0.25, 0.25);
  signature->GetOutput()->SetPoints(edited);
  context->Modified();
  context->Update();
  EXPECT_FALSE(context->GetReusedRobustOperators());

  // The default mode attaches nothing.
  signature->RobustOff();
  context->Update();
  EXPECT_FALSE(context->GetReusedRobustOperators());
}

/// The bunny without the triangles around vertex 0: one small hole.
vtkSmartPointer<vtkPolyData> holedBunny()
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto kept = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType* corners = nullptr;
  vtkIdType count = 0;
  vtkCellArray* polys = bunny->GetPolys();
  for (polys->InitTraversal(); polys->GetNextCell(count, corners);)
  {
    if (std::find(corners, corners + count, vtkIdType(0)) == corners + count)
    {
      kept->InsertNextCell(count, corners);
    }
  }
  bunny->SetPolys(kept);
  return bunny;
}

TEST(RobustSignatureFilters, SmallHolesAreCappedForTheHeatStepsAndTheOutputKeepsTheInputsPoints)
{
  vtkSmartPointer<vtkPolyData> holed = holedBunny();
  const vtkIdType cells = holed->GetNumberOfCells();
  const RobustPipeline pipeline(holed);
  vtkPolyData* out = pipeline.context->GetOutput();
  EXPECT_EQ(out->GetNumberOfPoints(), holed->GetNumberOfPoints());
  EXPECT_EQ(out->GetNumberOfCells(), cells);
  EXPECT_EQ(holed->GetNumberOfCells(), cells); // the input is not modified
  EXPECT_EQ(out->GetPointData()->GetArray("LPS")->GetNumberOfTuples(), holed->GetNumberOfPoints());
  vtkDataArray* caps = out->GetFieldData()->GetArray("LPSHoleCaps");
  ASSERT_NE(caps, nullptr);
  EXPECT_EQ(caps->GetComponent(0, 0), 1.0); // one hole, capped
  EXPECT_EQ(caps->GetComponent(1, 0), pipeline.signature->GetRobustHoleCapPerimeter());
  EXPECT_TRUE(pipeline.context->GetReusedRobustOperators());
  const vtkSmartPointer<vtkDataArray> capped = pipeline.signature->GetOutput()->GetPointData()->GetArray("LPS");

  // Without caps the values next to the hole change; the context then builds its own operators where the
  // signature's capped otherwise.
  auto open = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  open->RobustOn();
  open->SetRobustHoleCapPerimeter(0.0);
  open->SetInputData(holed);
  open->Update();
  EXPECT_EQ(open->GetOutput()->GetFieldData()->GetArray("LPSHoleCaps")->GetComponent(0, 0), 0.0);
  vtkDataArray* uncapped = open->GetOutput()->GetPointData()->GetArray("LPS");
  double difference = 0.0;
  for (vtkIdType i = 0; i < capped->GetNumberOfValues(); ++i)
  {
    difference =
      std::max(difference, std::abs(capped->GetVariantValue(i).ToDouble() - uncapped->GetVariantValue(i).ToDouble()));
  }
  EXPECT_GT(difference, 0.0);
  pipeline.context->SetRobustHoleCapPerimeter(0.0);
  pipeline.context->Update();
  EXPECT_FALSE(pipeline.context->GetReusedRobustOperators());
}

TEST(RobustSignatureFilters, ThePapersPropertiesSetInTheRobustModeDrawAWarningNamingThem)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  MessageCatcher signatureMessages(signature);
  signature->SetInputData(bunny);
  signature->Update();
  EXPECT_TRUE(signatureMessages.Warnings.empty()); // the defaults: nothing to say
  signature->SetNumberOfLevels(10);
  signature->SetSigmaFactor(2.0);
  signature->Update();
  EXPECT_TRUE(signatureMessages.warningContains("NumberOfLevels, SigmaFactor set the paper's pyramid"));
  EXPECT_TRUE(signatureMessages.warningContains("Turn Robust off"));
  EXPECT_EQ(signature->GetOutput()->GetPointData()->GetArray("LPS")->GetNumberOfComponents(), 32);
  // Checked in either mode: a bad paper value is an error even while Robust is on.
  signature->SetNumberOfLevels(0);
  signature->Update();
  EXPECT_TRUE(signatureMessages.errorContains("NumberOfLevels is 0"));
  EXPECT_EQ(signature->GetOutput()->GetNumberOfPoints(), 0);

  auto context = vtkSmartPointer<vtkContextSignature>::New();
  MessageCatcher contextMessages(context);
  context->SetInputData(RobustPipeline(bunny).signature->GetOutput());
  context->SetNumberOfRings(4);
  context->Update();
  EXPECT_TRUE(contextMessages.warningContains("NumberOfRings sets the paper's hop rings"));
  EXPECT_EQ(context->GetOutput()->GetFieldData()->GetArray("ContextRobust")->GetTuple1(0), 1.0);
}

TEST(RobustSignatureFilters, RobustContextMatchesThroughTheMatcher)
{
  vtkSmartPointer<vtkPolyData> out = robustContextOf(readBundled("bunny_npm.off"));
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  matcher->SetInputData(0, out);
  matcher->SetSourcePointId(100);
  matcher->Update();
  EXPECT_GT(matcher->GetOutput(1)->GetNumberOfPoints(), 0);
}

TEST(RobustSignatureFilters, BadParametersAndInputGiveAnErrorAndAnEmptyOutput)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  const vtkMTimeType before = bunny->GetMTime();
  const auto expectFails = [&](vtkPolyDataAlgorithm* filter, vtkPolyData* input, const char* needle) {
    MessageCatcher messages(filter);
    filter->SetInputData(input);
    filter->Update();
    EXPECT_EQ(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
    EXPECT_TRUE(messages.errorContains(needle)) << needle;
  };
  for (const double bad : { 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() })
  {
    auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    signature->RobustOn();
    signature->SetRobustDiffusionFactor(bad);
    expectFails(signature, bunny, "RobustDiffusionFactor");
    auto context = vtkSmartPointer<vtkContextSignature>::New();
    context->RobustOn();
    context->SetRobustDiffusionFactor(bad);
    expectFails(context, robustContextOf(bunny), "RobustDiffusionFactor");
  }
  auto levels = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  levels->RobustOn();
  levels->SetRobustNumberOfLevels(0);
  expectFails(levels, bunny, "RobustNumberOfLevels");
  auto scales = vtkSmartPointer<vtkContextSignature>::New();
  scales->RobustOn();
  scales->SetRobustNumberOfScales(-1);
  expectFails(scales, robustContextOf(bunny), "RobustNumberOfScales");
  for (const double bad : { -0.01, std::numeric_limits<double>::quiet_NaN() })
  {
    auto spacing = vtkSmartPointer<vtkContextSignature>::New();
    spacing->RobustOn();
    spacing->SetRobustCoarseSpacing(bad);
    expectFails(spacing, robustContextOf(bunny), "RobustCoarseSpacing");
    auto weight = vtkSmartPointer<vtkContextSignature>::New();
    weight->RobustOn();
    weight->SetRobustHandednessWeight(bad);
    expectFails(weight, robustContextOf(bunny), "RobustHandednessWeight");
    auto signatureCaps = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    signatureCaps->RobustOn();
    signatureCaps->SetRobustHoleCapPerimeter(bad);
    expectFails(signatureCaps, bunny, "RobustHoleCapPerimeter");
    auto contextCaps = vtkSmartPointer<vtkContextSignature>::New();
    contextCaps->RobustOn();
    contextCaps->SetRobustHoleCapPerimeter(bad);
    expectFails(contextCaps, robustContextOf(bunny), "RobustHoleCapPerimeter");
  }

  // Zero area: every point at the origin.
  auto flat = vtkSmartPointer<vtkPolyData>::New();
  flat->DeepCopy(bunny);
  for (vtkIdType i = 0; i < flat->GetNumberOfPoints(); ++i)
  {
    flat->GetPoints()->SetPoint(i, 0.0, 0.0, 0.0);
  }
  auto zeroArea = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  zeroArea->RobustOn();
  expectFails(zeroArea, flat, "area");
  // NaN coordinates.
  auto nan = vtkSmartPointer<vtkPolyData>::New();
  nan->DeepCopy(bunny);
  nan->GetPoints()->SetPoint(3, std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0);
  auto nanFilter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  nanFilter->RobustOn();
  expectFails(nanFilter, nan, "NaN");
  // A signed array cannot feed the robust context (χ² needs values ≥ 0).
  auto signedInput = vtkSmartPointer<vtkPolyData>::New();
  signedInput->ShallowCopy(bunny);
  auto values = vtkSmartPointer<vtkDoubleArray>::New();
  values->SetName("LPS");
  values->SetNumberOfTuples(bunny->GetNumberOfPoints());
  values->Fill(-1.0);
  signedInput->GetPointData()->AddArray(values);
  auto signedContext = vtkSmartPointer<vtkContextSignature>::New();
  signedContext->RobustOn();
  expectFails(signedContext, signedInput, "negative");
  EXPECT_EQ(bunny->GetMTime(), before);
  EXPECT_EQ(bunny->GetPointData()->GetArray("LPS"), nullptr);
}

} // namespace
