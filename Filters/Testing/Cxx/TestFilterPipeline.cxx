// Pipeline behaviour of every filter: an abort set from a progress observer stops it promptly with an
// empty output, and one and two STDThread threads give the same arrays bit for bit.
#include "vtkContextSignature.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkSignatureMatcher.h"
#include "vtkWaveKernelSignature.h"

#include "lpsTestHelpers.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace
{

/// The bunny with a 6-level 3DLPS and its 2-ring context: the input every filter accepts.
vtkPolyData* bunnyWithSignatures()
{
  static vtkSmartPointer<vtkPolyData> mesh = [] {
    auto lps = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    lps->RobustOff(); // the paper's mode (Robust is the default)
    lps->SetNumberOfLevels(6);
    lps->SetInputData(readBundled("bunny_npm.off"));
    auto context = vtkSmartPointer<vtkContextSignature>::New();
    context->RobustOff(); // the paper's mode (Robust is the default)
    context->SetNumberOfRings(2);
    context->SetInputConnection(lps->GetOutputPort());
    context->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(context->GetOutput());
    return copy;
  }();
  return mesh;
}

struct FilterCase
{
  const char* name;
  std::function<vtkSmartPointer<vtkAlgorithm>()> make;
};

const std::vector<FilterCase>& filters()
{
  static const std::vector<FilterCase> cases = {
    { "3DLPS",
      [] {
        auto f = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
        f->RobustOff(); // the paper's mode (Robust is the default)
        f->SetNumberOfLevels(8);
        f->OutputDeltaCoordinatesOn();
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "3DLPS, Gaussian updated",
      [] {
        auto f = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
        f->RobustOff(); // the paper's mode (Robust is the default)
        f->SetNumberOfLevels(4);
        f->SetGaussianWeightsToUpdated();
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Context",
      [] {
        auto f = vtkSmartPointer<vtkContextSignature>::New();
        f->RobustOff(); // the paper's mode (Robust is the default)
        f->SetNumberOfRings(6);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Matcher",
      [] {
        auto f = vtkSmartPointer<vtkSignatureMatcher>::New();
        for (vtkIdType id = 0; id < 1800; id += 90)
        {
          f->AddSourcePointId(id); // 20 sources: progress (and the abort check) after each
        }
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Segmentation",
      [] {
        auto f = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
        f->SetNumberOfSegments(4);
        f->SetLevel(3);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "HKS",
      [] {
        auto f = vtkSmartPointer<vtkHeatKernelSignature>::New();
        f->SetNumberOfEigenpairs(20);
        f->SetNumberOfSamples(10);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "WKS",
      [] {
        auto f = vtkSmartPointer<vtkWaveKernelSignature>::New();
        f->SetNumberOfEigenpairs(20);
        f->SetNumberOfSamples(10);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
  };
  return cases;
}

/// Every value of every point and cell array of every output port (as doubles: labels are small integers).
std::map<std::string, std::vector<double>> outputs(vtkAlgorithm* filter)
{
  std::map<std::string, std::vector<double>> values;
  for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
  {
    auto* out = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(port));
    for (vtkFieldData* data :
      { static_cast<vtkFieldData*>(out->GetPointData()), static_cast<vtkFieldData*>(out->GetCellData()) })
    {
      for (int a = 0; a < data->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* array = data->GetArray(a);
        std::vector<double>& v =
          values[std::to_string(port) + (data == out->GetPointData() ? " point " : " cell ") + array->GetName()];
        for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
        {
          v.push_back(array->GetComponent(i / array->GetNumberOfComponents(), i % array->GetNumberOfComponents()));
        }
      }
    }
  }
  return values;
}

TEST(FilterPipeline, OneAndTwoThreadsAgreeBitForBit)
{
  for (const FilterCase& c : filters())
  {
    std::vector<std::map<std::string, std::vector<double>>> runs;
    for (const char* backend : { "Sequential", "STDThread" })
    {
      vtkSMPTools::SetBackend(backend);
      vtkSMPTools::Initialize(2);
      vtkSmartPointer<vtkAlgorithm> filter = c.make(); // a new filter: no operators kept from the other run
      filter->SetInputDataObject(0, bunnyWithSignatures());
      filter->Update();
      runs.push_back(outputs(filter));
    }
    vtkSMPTools::SetBackend("Sequential");
    ASSERT_EQ(runs[0].size(), runs[1].size()) << c.name;
    EXPECT_GE(runs[0].size(), 2u) << c.name; // the input's arrays and the result
    for (const auto& [name, values] : runs[0])
    {
      const std::vector<double>& other = runs[1].at(name);
      ASSERT_EQ(values.size(), other.size()) << c.name << ": " << name;
      EXPECT_EQ(0, values.empty() ? 0 : std::memcmp(values.data(), other.data(), values.size() * sizeof(double)))
        << c.name << ": " << name << " differs between 1 and 2 threads";
    }
  }
}

TEST(FilterPipeline, AnAbortFromAProgressObserverStopsPromptlyWithAnEmptyOutput)
{
  for (const FilterCase& c : filters())
  {
    vtkSmartPointer<vtkAlgorithm> filter = c.make();
    MessageCatcher messages(filter);
    const AbortOnProgress probe(filter, 0.0); // the first report from inside RequestData
    filter->SetInputDataObject(0, bunnyWithSignatures());
    filter->Update();
    EXPECT_TRUE(probe.Aborted) << c.name << ": no progress reported";
    EXPECT_EQ(probe.EventsAfterAbort, 0) << c.name << ": went on after the abort";
    EXPECT_EQ(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints(), 0) << c.name;
    EXPECT_TRUE(messages.Errors.empty()) << c.name << ": an abort is not an error";
  }
}

TEST(FilterPipeline, ChangingAPropertyReExecutesAndAnUnchangedOneDoesNot)
{
  for (const FilterCase& c : filters())
  {
    vtkSmartPointer<vtkAlgorithm> filter = c.make();
    filter->SetInputDataObject(0, bunnyWithSignatures());
    filter->Update();
    auto* out = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
    const vtkMTimeType first = out->GetMTime();
    filter->Update();
    EXPECT_EQ(out->GetMTime(), first) << c.name << ": re-executed with nothing changed";
    filter->Modified();
    filter->Update();
    EXPECT_GT(out->GetMTime(), first) << c.name << ": not re-executed after Modified()";
  }
}

} // namespace

namespace
{
TEST(FilterPipeline, TheContextKeepsItsRingsForTheSameGeometryAndRebuildsThemForANewOne)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled("sphere.off");
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  signature->RobustOff();
  signature->SetNumberOfLevels(4);
  signature->SetInputData(mesh);
  auto context = vtkSmartPointer<vtkContextSignature>::New();
  context->RobustOff();
  context->SetInputConnection(signature->GetOutputPort());
  context->Update();
  EXPECT_FALSE(context->GetReusedRings());
  auto first = vtkSmartPointer<vtkPolyData>::New();
  first->DeepCopy(context->GetOutput());

  context->SetNumberOfRings(3); // new rings asked for, the same mesh: its one-rings serve again
  context->Update();
  EXPECT_TRUE(context->GetReusedRings());
  context->SetNumberOfRings(10);
  context->Update();
  EXPECT_TRUE(context->GetReusedRings());
  vtkDataArray* a = first->GetPointData()->GetArray("ContextLPS");
  vtkDataArray* b = context->GetOutput()->GetPointData()->GetArray("ContextLPS");
  ASSERT_EQ(a->GetNumberOfValues(), b->GetNumberOfValues());
  for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
  {
    ASSERT_EQ(a->GetComponent(k / a->GetNumberOfComponents(), static_cast<int>(k % a->GetNumberOfComponents())),
      b->GetComponent(k / b->GetNumberOfComponents(), static_cast<int>(k % b->GetNumberOfComponents())))
      << "value " << k;
  }

  mesh->GetPoints()->Modified(); // a new geometry (as an upstream filter that moved the points would give)
  context->Update();
  EXPECT_FALSE(context->GetReusedRings());
}
} // namespace
