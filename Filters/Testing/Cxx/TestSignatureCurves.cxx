#include "vtkLaplacianPyramidSignature.h"
#include "vtkSignatureCurves.h"

#include "lpsTestHelpers.h"

#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <gtest/gtest.h>

#include <string>

namespace
{

/// The bundled teapot with an 8-level signature; computed once for all tests.
vtkPolyData* teapotWithSignature()
{
  static vtkSmartPointer<vtkPolyData> teapot = [] {
    auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    signature->RobustOff(); // the paper's mode (Robust is the default)
    signature->SetInputData(readBundled("teapot_npm.off"));
    signature->SetNumberOfLevels(8);
    signature->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(signature->GetOutput());
    return copy;
  }();
  return teapot;
}

vtkSmartPointer<vtkSelection> pointIdSelection(std::initializer_list<vtkIdType> ids, int fieldType)
{
  auto list = vtkSmartPointer<vtkIdTypeArray>::New();
  for (const vtkIdType id : ids)
  {
    list->InsertNextValue(id);
  }
  auto node = vtkSmartPointer<vtkSelectionNode>::New();
  node->SetContentType(vtkSelectionNode::INDICES);
  node->SetFieldType(fieldType);
  node->SetSelectionList(list);
  auto selection = vtkSmartPointer<vtkSelection>::New();
  selection->AddNode(node);
  return selection;
}

TEST(vtkSignatureCurves, ARobustSignatureGivesOneRowPerLevelTheSumOfItsTwoParts)
{
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New(); // the default: robust, 16 levels
  signature->SetInputData(readBundled("teapot_npm.off"));
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  curves->SetInputConnection(signature->GetOutputPort());
  curves->AddPointId(7);
  curves->Update();
  vtkTable* table = curves->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 16);
  vtkDataArray* lpsArray = signature->GetOutput()->GetPointData()->GetArray("LPS");
  ASSERT_EQ(lpsArray->GetNumberOfComponents(), 32);
  for (int k = 0; k < 16; ++k)
  {
    EXPECT_EQ(table->GetValueByName(k, "Level").ToInt(), k + 1);
    EXPECT_EQ(table->GetValueByName(k, "Point 7").ToDouble(),
      lpsArray->GetComponent(7, 2 * k) + lpsArray->GetComponent(7, 2 * k + 1));
  }
}

TEST(vtkSignatureCurves, ColumnsAreTheLevelsAndThePointsSignatures)
{
  vtkPolyData* teapot = teapotWithSignature();
  const vtkMTimeType inputTime = teapot->GetMTime();
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  curves->SetInputData(teapot);
  curves->AddPointId(100);
  curves->AddPointId(5);
  curves->AddPointId(100); // repeated: one column
  curves->Update();
  vtkTable* table = curves->GetOutput();
  ASSERT_EQ(table->GetNumberOfColumns(), 3);
  ASSERT_EQ(table->GetNumberOfRows(), 8);
  EXPECT_STREQ(table->GetColumnName(0), "Level");
  EXPECT_STREQ(table->GetColumnName(1), "Point 100");
  EXPECT_STREQ(table->GetColumnName(2), "Point 5");
  auto* level = vtkIntArray::SafeDownCast(table->GetColumn(0));
  ASSERT_NE(level, nullptr);
  vtkDataArray* lps = teapot->GetPointData()->GetArray("LPS");
  for (int k = 0; k < 8; ++k)
  {
    EXPECT_EQ(level->GetValue(k), k + 1);
    EXPECT_EQ(table->GetValueByName(k, "Point 100").ToDouble(), lps->GetComponent(100, k));
    EXPECT_EQ(table->GetValueByName(k, "Point 5").ToDouble(), lps->GetComponent(5, k));
  }
  EXPECT_EQ(teapot->GetMTime(), inputTime);
}

TEST(vtkSignatureCurves, ASelectionReplacesThePointIds)
{
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  curves->SetInputData(teapotWithSignature());
  curves->AddPointId(1);
  curves->SetInputData(1, pointIdSelection({ 7, 300 }, vtkSelectionNode::POINT));
  curves->Update();
  vtkTable* table = curves->GetOutput();
  ASSERT_EQ(table->GetNumberOfColumns(), 3);
  EXPECT_STREQ(table->GetColumnName(1), "Point 7");
  EXPECT_STREQ(table->GetColumnName(2), "Point 300");
}

TEST(vtkSignatureCurves, AnotherArrayGivesItsComponents)
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(teapotWithSignature());
  auto three = vtkSmartPointer<vtkDoubleArray>::New();
  three->SetName("Three");
  three->SetNumberOfComponents(3);
  three->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    three->SetTuple3(i, i, 10.0 * i, 100.0 * i);
  }
  mesh->GetPointData()->AddArray(three);
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  curves->SetInputData(mesh);
  curves->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Three");
  curves->AddPointId(2);
  curves->Update();
  vtkTable* table = curves->GetOutput();
  ASSERT_EQ(table->GetNumberOfRows(), 3);
  EXPECT_EQ(table->GetValueByName(0, "Point 2").ToDouble(), 2.0);
  EXPECT_EQ(table->GetValueByName(2, "Point 2").ToDouble(), 200.0);
}

TEST(vtkSignatureCurves, BadIdsAreErrorsThatGiveTheRange)
{
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  MessageCatcher messages(curves);
  curves->SetInputData(teapotWithSignature());
  curves->AddPointId(3);
  curves->AddPointId(792);
  curves->Update();
  EXPECT_TRUE(messages.errorContains("Point 792 is out of range: the input has 792 points (ids 0..791)"))
    << (messages.Errors.empty() ? "no error" : messages.Errors[0]);
  EXPECT_EQ(curves->GetOutput()->GetNumberOfColumns(), 0);

  curves->RemoveAllPointIds();
  curves->AddPointId(-1);
  curves->Update();
  EXPECT_TRUE(messages.errorContains("Point -1 is out of range"));
}

TEST(vtkSignatureCurves, CellSelectionsAndMissingSignaturesAreErrors)
{
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  MessageCatcher messages(curves);
  curves->SetInputData(teapotWithSignature());
  curves->SetInputData(1, pointIdSelection({ 1 }, vtkSelectionNode::CELL));
  curves->Update();
  EXPECT_TRUE(messages.errorContains("The selection must pick points by id"));

  auto bare = vtkSmartPointer<vtkSignatureCurves>::New();
  MessageCatcher bareMessages(bare);
  bare->SetInputData(readBundled("teapot_npm.off"));
  bare->AddPointId(0);
  bare->Update();
  EXPECT_TRUE(bareMessages.errorContains("no point signature array (default LPS)"));
}

TEST(vtkSignatureCurves, NoPointsWarnsAndKeepsTheLevelColumn)
{
  auto curves = vtkSmartPointer<vtkSignatureCurves>::New();
  MessageCatcher messages(curves);
  curves->SetInputData(teapotWithSignature());
  curves->Update();
  EXPECT_TRUE(messages.warningContains("No points: set Point Ids"));
  ASSERT_EQ(curves->GetOutput()->GetNumberOfColumns(), 1);
  EXPECT_EQ(curves->GetOutput()->GetNumberOfRows(), 8);
}

} // namespace
