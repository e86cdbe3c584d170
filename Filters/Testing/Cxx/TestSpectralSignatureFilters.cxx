#include "vtkHeatKernelSignature.h"
#include "vtkOFFMeshReader.h"
#include "vtkWaveKernelSignature.h"

#include "lpsTestHelpers.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <string>

namespace
{

template <typename Filter>
void checkArrays(const char* arrayName, const char* sampleName)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<Filter>::New();
  filter->SetNumberOfEigenpairs(40);
  filter->SetNumberOfSamples(16);
  filter->SetInputData(bunny);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  vtkDataArray* signature = out->GetPointData()->GetArray(arrayName);
  ASSERT_NE(signature, nullptr) << arrayName;
  EXPECT_EQ(signature->GetNumberOfComponents(), 16);
  EXPECT_EQ(signature->GetNumberOfTuples(), 1839);
  vtkDataArray* eigenvalues = out->GetFieldData()->GetArray("LaplacianEigenvalues");
  ASSERT_NE(eigenvalues, nullptr);
  EXPECT_EQ(eigenvalues->GetNumberOfTuples(), 40);
  EXPECT_NEAR(eigenvalues->GetTuple1(0), 0.0, 1e-8);
  for (vtkIdType k = 1; k < 40; ++k)
  {
    EXPECT_GE(eigenvalues->GetTuple1(k), eigenvalues->GetTuple1(k - 1));
  }
  ASSERT_NE(out->GetFieldData()->GetArray(sampleName), nullptr);
  EXPECT_EQ(out->GetFieldData()->GetArray(sampleName)->GetNumberOfTuples(), 16);
  double range[2];
  signature->GetRange(range, 0);
  EXPECT_GT(range[0], 0.0); // φ_0² > 0 everywhere
  EXPECT_LT(range[0], range[1]);
  EXPECT_EQ(bunny->GetPointData()->GetNumberOfArrays(), 0); // input untouched
}

TEST(vtkHeatKernelSignature, ArraysAndEigenvalues)
{
  checkArrays<vtkHeatKernelSignature>("HKS", "HKSTimes");
}

TEST(vtkWaveKernelSignature, ArraysAndEigenvalues)
{
  checkArrays<vtkWaveKernelSignature>("WKS", "WKSEnergies");
}

TEST(vtkHeatKernelSignature, BadParametersAndEmptyInputs)
{
  vtkSmartPointer<vtkPolyData> sphere = readBundled("sphere.off");
  auto filter = vtkSmartPointer<vtkHeatKernelSignature>::New();
  MessageCatcher messages(filter);
  filter->SetInputData(sphere);
  filter->SetNumberOfEigenpairs(500);
  filter->Update();
  EXPECT_TRUE(messages.errorContains("only 162 points"));
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  filter->SetNumberOfEigenpairs(1);
  filter->Update();
  EXPECT_TRUE(messages.errorContains("NumberOfEigenpairs is 1"));
  filter->SetNumberOfEigenpairs(10);
  filter->SetNumberOfSamples(0);
  filter->Update();
  EXPECT_TRUE(messages.errorContains("NumberOfSamples is 0"));
  filter->SetNumberOfSamples(10);
  filter->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  filter->Update();
  EXPECT_TRUE(messages.warningContains("0 points and 0 cells"));
}

} // namespace
