// toTriangleMesh: the copy of triangle meshes on the SMP threads gives what the general conversion gives.
#include "lpsVTKMeshConversion.h"

#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace
{
/// The same surface through the general path: its first triangle given as a strip of one triangle (a strip sends
/// every cell through the iterator and the fan triangulation).
vtkSmartPointer<vtkPolyData> withFirstTriangleAsStrip(vtkPolyData* mesh)
{
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto strips = vtkSmartPointer<vtkCellArray>::New();
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (vtkIdType c = 0; c < mesh->GetPolys()->GetNumberOfCells(); ++c)
  {
    mesh->GetPolys()->GetCellAtId(c, size, ids);
    (c == 0 ? strips : polys)->InsertNextCell(size, ids);
  }
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->SetPoints(mesh->GetPoints());
  copy->SetPolys(polys);
  copy->SetStrips(strips);
  return copy;
}

class MeshConversion : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(2);
  }
  void TearDown() override { vtkSMPTools::SetBackend("Sequential"); }
};
} // namespace

TEST_F(MeshConversion, TrianglesCopiedSideBySideMatchTheGeneralPath)
{
  vtkSmartPointer<vtkPolyData> wolf = readBundled("wolf0.off");
  const lps::adapters::TriangleMeshView fast = lps::adapters::toTriangleMesh(wolf);
  const lps::adapters::TriangleMeshView general = lps::adapters::toTriangleMesh(withFirstTriangleAsStrip(wolf));
  ASSERT_EQ(fast.triangles.rows(), wolf->GetNumberOfPolys());
  EXPECT_EQ(fast.positions, general.positions);
  // The strip's triangle comes last in the general path's order.
  EXPECT_EQ(fast.triangles.bottomRows(fast.triangles.rows() - 1), general.triangles.topRows(fast.triangles.rows() - 1));
  EXPECT_EQ(fast.triangles.row(0), general.triangles.bottomRows(1));
  EXPECT_EQ(fast.triangulatedPolygons, 0);

  // 32-bit cell storage and float points take the same values.
  auto narrow = vtkSmartPointer<vtkPolyData>::New();
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->DeepCopy(wolf->GetPolys());
  ASSERT_TRUE(cells->ConvertTo32BitStorage());
  ASSERT_FALSE(cells->IsStorage64Bit());
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->DeepCopy(wolf->GetPoints());
  ASSERT_TRUE(vtkFloatArray::SafeDownCast(points->GetData()));
  narrow->SetPoints(points);
  narrow->SetPolys(cells);
  const lps::adapters::TriangleMeshView fromNarrow = lps::adapters::toTriangleMesh(narrow);
  EXPECT_EQ(fromNarrow.triangles, fast.triangles);
  EXPECT_EQ(fromNarrow.positions, fast.positions.cast<float>().cast<double>());
}

TEST_F(MeshConversion, ACornerOutsideThePointsIsReportedOnEitherPath)
{
  vtkSmartPointer<vtkPolyData> wolf = readBundled("wolf0.off");
  const vtkIdType n = wolf->GetNumberOfPoints();
  wolf->GetPolys()->ReplaceCellPointAtId(wolf->GetNumberOfPolys() / 2, 1, n + 5);
  const vtkSmartPointer<vtkPolyData> general = withFirstTriangleAsStrip(wolf);
  for (vtkPolyData* mesh : { wolf.Get(), general.Get() })
  {
    try
    {
      lps::adapters::toTriangleMesh(mesh);
      ADD_FAILURE() << "no error for a corner outside the points";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find("refers to point " + std::to_string(n + 5)), std::string::npos) << e.what();
    }
  }
}
