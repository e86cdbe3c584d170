// Runs the installed vtkLaplacianPyramidSignature on an octahedron built here, and the installed core's mean edge
// length on the same mesh; prints one value of each so the test can check them.
#include <vtkLaplacianPyramidSignature.h>

#include <MeshTopology.h>

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cstdio>

int main()
{
  const double xyz[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  const vtkIdType faces[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 }, { 1, 2, 5 },
    { 3, 1, 5 }, { 0, 3, 5 } };
  vtkNew<vtkPoints> points;
  for (const auto& p : xyz)
  {
    points->InsertNextPoint(p);
  }
  vtkNew<vtkCellArray> polys;
  for (const auto& f : faces)
  {
    polys->InsertNextCell(3, f);
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(points);
  mesh->SetPolys(polys);

  vtkNew<vtkLaplacianPyramidSignature> lps;
  lps->SetInputData(mesh);
  lps->RobustOff(); // the paper's signature, whose three levels are asked for
  lps->SetNumberOfLevels(3);
  lps->Update();
  vtkDataArray* s = lps->GetOutput()->GetPointData()->GetArray("LPS");
  if (!s || s->GetNumberOfTuples() != 6 || s->GetNumberOfComponents() != 3)
  {
    std::fprintf(stderr, "lps-downstream: no 6 x 3 LPS array\n");
    return 1;
  }
  std::printf("lps-downstream: LPS level 1 of vertex 0 = %.6g\n", s->GetComponent(0, 0));

  lps::Points p(6, 3);
  lps::Triangles t(8, 3);
  for (int i = 0; i < 6; ++i)
  {
    p.row(i) << xyz[i][0], xyz[i][1], xyz[i][2];
  }
  for (int i = 0; i < 8; ++i)
  {
    t.row(i) << faces[i][0], faces[i][1], faces[i][2];
  }
  std::printf("lps-downstream: mean edge length = %.6g\n", lps::meanEdgeLength(p, t, lps::buildMeshTopology(6, t)));
  return 0;
}
