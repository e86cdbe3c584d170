// vtkFastXMLPolyDataWriter round trips through VTK's own reader: every cell kind, point, cell and field arrays of
// every numeric type (component names, active scalars), on the Linux path and the portable one; the descriptors in
// single precision; an array it does not encode (strings) through vtkXMLPolyDataWriter; a file it cannot write.
#include "vtkFastXMLPolyDataWriter.h"

#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnsignedCharArray.h>
#include <vtkXMLPolyDataReader.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{

vtkSmartPointer<vtkPolyData> sampleMesh()
{
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < 40; ++i)
  {
    points->InsertNextPoint(std::cos(0.3 * i), std::sin(0.7 * i), 0.01 * i * i);
  }
  mesh->SetPoints(points);
  vtkNew<vtkCellArray> verts, lines, polys, strips;
  const vtkIdType vertex[1] = { 3 }, line[3] = { 0, 5, 9 }, quad[4] = { 1, 2, 3, 4 }, strip[5] = { 10, 11, 12, 13, 14 };
  verts->InsertNextCell(1, vertex);
  lines->InsertNextCell(3, line);
  for (vtkIdType t = 0; t + 2 < 40; t += 3)
  {
    const vtkIdType triangle[3] = { t, t + 1, t + 2 };
    polys->InsertNextCell(3, triangle);
  }
  polys->InsertNextCell(4, quad);
  strips->InsertNextCell(5, strip);
  mesh->SetVerts(verts);
  mesh->SetLines(lines);
  mesh->SetPolys(polys);
  mesh->SetStrips(strips);
  vtkNew<vtkDoubleArray> lps;
  lps->SetName("LPS");
  lps->SetNumberOfComponents(3);
  lps->SetNumberOfTuples(40);
  vtkNew<vtkIntArray> labels;
  labels->SetName("Labels");
  labels->SetNumberOfTuples(40);
  vtkNew<vtkUnsignedCharArray> seen;
  seen->SetName("Visible");
  seen->SetNumberOfTuples(40);
  for (vtkIdType i = 0; i < 40; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      lps->SetComponent(i, c, 1.0 / (3.0 + i + c)); // not exact in a float
    }
    labels->SetValue(i, static_cast<int>(i % 7) - 3);
    seen->SetValue(i, static_cast<unsigned char>(i % 2));
  }
  lps->SetComponentName(0, "S1");
  mesh->GetPointData()->AddArray(lps);
  mesh->GetPointData()->AddArray(labels);
  mesh->GetPointData()->AddArray(seen);
  mesh->GetPointData()->SetActiveScalars("Labels");
  vtkNew<vtkIdTypeArray> cellIds;
  cellIds->SetName("CellIds");
  cellIds->SetNumberOfTuples(mesh->GetNumberOfCells());
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    cellIds->SetValue(c, 1000 + c);
  }
  mesh->GetCellData()->AddArray(cellIds);
  vtkNew<vtkFloatArray> sigma;
  sigma->SetName("LPSSigma");
  sigma->InsertNextValue(0.25f);
  mesh->GetFieldData()->AddArray(sigma);
  return mesh;
}

vtkSmartPointer<vtkPolyData> readBack(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetErrorCode(), 0) << path;
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->ShallowCopy(reader->GetOutput());
  return mesh;
}

void expectSameArrays(vtkDataSetAttributes* written, vtkDataSetAttributes* read, double tolerance)
{
  ASSERT_EQ(written->GetNumberOfArrays(), read->GetNumberOfArrays());
  for (int i = 0; i < written->GetNumberOfArrays(); ++i)
  {
    vtkDataArray* a = written->GetArray(i);
    vtkDataArray* b = read->GetArray(a->GetName());
    ASSERT_NE(b, nullptr) << a->GetName();
    ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples()) << a->GetName();
    ASSERT_EQ(a->GetNumberOfComponents(), b->GetNumberOfComponents()) << a->GetName();
    for (vtkIdType k = 0; k < a->GetNumberOfValues(); ++k)
    {
      const double x =
        a->GetComponent(k / a->GetNumberOfComponents(), static_cast<int>(k % a->GetNumberOfComponents()));
      const double y =
        b->GetComponent(k / b->GetNumberOfComponents(), static_cast<int>(k % b->GetNumberOfComponents()));
      ASSERT_NEAR(x, y, tolerance * std::abs(x)) << a->GetName() << " value " << k;
    }
  }
}

void expectSameMesh(vtkPolyData* written, vtkPolyData* read, double descriptorTolerance)
{
  ASSERT_EQ(written->GetNumberOfPoints(), read->GetNumberOfPoints());
  for (vtkIdType i = 0; i < written->GetNumberOfPoints(); ++i)
  {
    double a[3], b[3];
    written->GetPoint(i, a);
    read->GetPoint(i, b);
    ASSERT_TRUE(a[0] == b[0] && a[1] == b[1] && a[2] == b[2]) << "point " << i;
  }
  for (auto cells :
    { std::make_pair(written->GetVerts(), read->GetVerts()), std::make_pair(written->GetLines(), read->GetLines()),
      std::make_pair(written->GetPolys(), read->GetPolys()), std::make_pair(written->GetStrips(), read->GetStrips()) })
  {
    ASSERT_EQ(cells.first->GetNumberOfCells(), cells.second->GetNumberOfCells());
    ASSERT_TRUE(cells.first->IsHomogeneous() == cells.second->IsHomogeneous());
    for (vtkIdType c = 0; c < cells.first->GetNumberOfCells(); ++c)
    {
      vtkNew<vtkIdList> a, b;
      cells.first->GetCellAtId(c, a);
      cells.second->GetCellAtId(c, b);
      ASSERT_EQ(a->GetNumberOfIds(), b->GetNumberOfIds());
      for (vtkIdType k = 0; k < a->GetNumberOfIds(); ++k)
      {
        ASSERT_EQ(a->GetId(k), b->GetId(k));
      }
    }
  }
  expectSameArrays(written->GetPointData(), read->GetPointData(), descriptorTolerance);
  expectSameArrays(written->GetCellData(), read->GetCellData(), 0.0);
  ASSERT_NE(read->GetFieldData()->GetArray("LPSSigma"), nullptr);
  EXPECT_EQ(read->GetFieldData()->GetArray("LPSSigma")->GetTuple1(0), 0.25);
  ASSERT_NE(read->GetPointData()->GetScalars(), nullptr);
  EXPECT_STREQ(read->GetPointData()->GetScalars()->GetName(), "Labels");
  EXPECT_STREQ(read->GetPointData()->GetArray("LPS")->GetComponentName(0), "S1");
}

TEST(vtkFastXMLPolyDataWriter, RoundTripsThroughVtksReaderOnBothPaths)
{
  vtkSmartPointer<vtkPolyData> mesh = sampleMesh();
  for (const bool portable : { false, true })
  {
    const std::string path =
      std::string(LPS_TEST_TEMP) + (portable ? "/fast_writer_portable.vtp" : "/fast_writer_linux.vtp");
    vtkNew<vtkFastXMLPolyDataWriter> writer;
    writer->SetFileName(path.c_str());
    writer->SetInputData(mesh);
    writer->SetPortableIO(portable);
    ASSERT_EQ(writer->Write(), 1);
    EXPECT_FALSE(writer->GetUsedVTKWriter());
    vtkSmartPointer<vtkPolyData> read = readBack(path);
    expectSameMesh(mesh, read, 0.0);
    EXPECT_EQ(read->GetPointData()->GetArray("LPS")->GetDataType(), VTK_DOUBLE);
  }
}

TEST(vtkFastXMLPolyDataWriter, WritesTheDescriptorsInSinglePrecisionOnRequest)
{
  vtkSmartPointer<vtkPolyData> mesh = sampleMesh();
  const std::string path = std::string(LPS_TEST_TEMP) + "/fast_writer_single.vtp";
  vtkNew<vtkFastXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  writer->SinglePrecisionDescriptorsOn();
  ASSERT_EQ(writer->Write(), 1);
  vtkSmartPointer<vtkPolyData> read = readBack(path);
  EXPECT_EQ(read->GetPointData()->GetArray("LPS")->GetDataType(), VTK_FLOAT);
  EXPECT_EQ(read->GetPointData()->GetArray("Labels")->GetDataType(), VTK_INT); // not a descriptor
  expectSameMesh(mesh, read, 1e-7);
  EXPECT_EQ(read->GetPointData()->GetArray("LPS")->GetComponent(5, 1), static_cast<float>(1.0 / 9.0));
  EXPECT_TRUE(vtkFastXMLPolyDataWriter::IsDescriptorArray("ContextLPS"));
  EXPECT_FALSE(vtkFastXMLPolyDataWriter::IsDescriptorArray("SegmentId"));
  EXPECT_FALSE(vtkFastXMLPolyDataWriter::IsDescriptorArray(nullptr));
}

TEST(vtkFastXMLPolyDataWriter, AStringArrayGoesThroughVtksWriterAndAnUnwritableFileIsAnError)
{
  vtkSmartPointer<vtkPolyData> mesh = sampleMesh();
  vtkNew<vtkStringArray> names;
  names->SetName("Names");
  names->InsertNextValue("cup");
  mesh->GetFieldData()->AddArray(names);
  const std::string path = std::string(LPS_TEST_TEMP) + "/fast_writer_strings.vtp";
  vtkNew<vtkFastXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(mesh);
  writer->SinglePrecisionDescriptorsOn();
  ASSERT_EQ(writer->Write(), 1);
  EXPECT_TRUE(writer->GetUsedVTKWriter());
  vtkSmartPointer<vtkPolyData> read = readBack(path);
  EXPECT_EQ(read->GetPointData()->GetArray("LPS")->GetDataType(), VTK_FLOAT);
  EXPECT_NE(read->GetFieldData()->GetAbstractArray("Names"), nullptr);

  for (const bool portable : { false, true })
  {
    vtkNew<vtkFastXMLPolyDataWriter> bad;
    bad->SetFileName((std::string(LPS_TEST_TEMP) + "/no such folder/out.vtp").c_str());
    bad->SetInputData(sampleMesh());
    bad->SetPortableIO(portable);
    MessageCatcher messages(bad);
    EXPECT_EQ(bad->Write(), 0);
    EXPECT_NE(bad->GetErrorCode(), 0);
    EXPECT_TRUE(messages.errorContains("Cannot write")) << "portable " << portable;
  }
  vtkNew<vtkFastXMLPolyDataWriter> unnamed;
  unnamed->SetInputData(mesh);
  MessageCatcher messages(unnamed);
  EXPECT_EQ(unnamed->Write(), 0);
  EXPECT_TRUE(messages.errorContains("No FileName"));
}

} // namespace
