#include "vtkHeatKernelSignature.h"
#include "vtkOFFMeshReader.h"
#include "vtkWaveKernelSignature.h"

#include "lpsTestHelpers.h"

#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <string>

namespace
{

template<typename Filter>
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

template<typename Filter>
void checkEigenpairsAreKept(const char* arrayName)
{
  vtkSmartPointer<vtkPolyData> bunny = readBundled("bunny_npm.off");
  auto filter = vtkSmartPointer<Filter>::New();
  filter->SetNumberOfEigenpairs(30);
  filter->SetNumberOfSamples(8);
  filter->SetInputData(bunny);
  filter->Update();
  EXPECT_FALSE(filter->GetReusedEigenpairs());
  EXPECT_GT(filter->GetEigenpairSeconds(), 0.0);

  // Only the samples change: the eigenpairs are reused, the result is a fresh filter's bit for bit.
  filter->SetNumberOfSamples(12);
  filter->Update();
  EXPECT_TRUE(filter->GetReusedEigenpairs());
  EXPECT_EQ(filter->GetEigenpairSeconds(), 0.0);
  auto fresh = vtkSmartPointer<Filter>::New();
  fresh->SetNumberOfEigenpairs(30);
  fresh->SetNumberOfSamples(12);
  fresh->SetInputData(bunny);
  fresh->Update();
  vtkDataArray* kept = filter->GetOutput()->GetPointData()->GetArray(arrayName);
  vtkDataArray* expected = fresh->GetOutput()->GetPointData()->GetArray(arrayName);
  ASSERT_EQ(kept->GetNumberOfComponents(), 12);
  for (vtkIdType i = 0; i < kept->GetNumberOfValues(); ++i)
  {
    ASSERT_EQ(kept->GetComponent(i / 12, i % 12), expected->GetComponent(i / 12, i % 12)) << i;
  }

  // The geometry or K changes: recomputed.
  bunny->GetPoints()->Modified();
  filter->Update();
  EXPECT_FALSE(filter->GetReusedEigenpairs());
  filter->SetNumberOfEigenpairs(20);
  filter->Update();
  EXPECT_FALSE(filter->GetReusedEigenpairs());
  EXPECT_EQ(filter->GetOutput()->GetFieldData()->GetArray("LaplacianEigenvalues")->GetNumberOfTuples(), 20);
  filter->ReleaseEigenpairCache();
  filter->SetNumberOfSamples(3);
  filter->Update();
  EXPECT_FALSE(filter->GetReusedEigenpairs());
}

TEST(vtkHeatKernelSignature, KeepsItsEigenpairsWhenOnlyTheTimesChange)
{
  checkEigenpairsAreKept<vtkHeatKernelSignature>("HKS");
}

TEST(vtkWaveKernelSignature, KeepsItsEigenpairsWhenOnlyTheEnergiesChange)
{
  checkEigenpairsAreKept<vtkWaveKernelSignature>("WKS");
}

} // namespace
