#include "lpsSteps.h"

#include "lpsMeshIO.h"

#include "vtkContextSignature.h"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <fstream>
#include <iostream>

namespace lps
{
namespace cli
{

vtkSmartPointer<vtkPolyData> withContext(vtkPolyData* mesh, const Arguments& args, const std::string& name)
{
  vtkSmartPointer<vtkPolyData> current = mesh;
  if (!mesh->GetPointData()->GetArray("LPS"))
  {
    vtkSmartPointer<vtkLaplacianPyramidSignature> signature = signatureFilter(args);
    signature->SetInputData(mesh);
    if (!updateReportingErrors(signature) || signature->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::cerr << "lps: error: the signature of '" << name << "' failed\n";
      return nullptr;
    }
    current = signature->GetOutput();
  }
  if (mesh->GetPointData()->GetArray("ContextLPS") && current == mesh && !args.get("--rings"))
  {
    return current; // already there, and no other ring count asked for
  }
  auto context = vtkSmartPointer<vtkContextSignature>::New();
  context->SetNumberOfRings(args.integer("--rings", 10));
  context->SetInputData(current);
  if (!updateReportingErrors(context) || context->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: the context signature of '" << name << "' failed\n";
    return nullptr;
  }
  return context->GetOutput();
}

vtkSmartPointer<vtkLabelSwopSegmentation> segmentationFilter(const Arguments& args)
{
  auto segmentation = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
  segmentation->SetNumberOfSegments(args.integer("-n", 2));
  segmentation->SetLevel(args.integer("--level", 15));
  segmentation->SetNumberOfRings(args.integer("--rings", 3));
  segmentation->SetSigma(args.number("--density-sigma", 0.0));
  segmentation->SetExemplarMode(args.choice("--exemplars",
    { { "minima", vtkLabelSwopSegmentation::EXEMPLARS_AT_MINIMA },
      { "maxima", vtkLabelSwopSegmentation::EXEMPLARS_AT_MAXIMA } },
    vtkLabelSwopSegmentation::EXEMPLARS_AT_MINIMA));
  segmentation->SetMergeCriterion(args.choice("--merge",
    { { "ward", vtkLabelSwopSegmentation::MERGE_BY_SIGNATURE_WARD },
      { "boundary", vtkLabelSwopSegmentation::MERGE_BY_BOUNDARY_DENSITY } },
    vtkLabelSwopSegmentation::MERGE_BY_SIGNATURE_WARD));
  return segmentation;
}

bool writeSegmentFile(vtkPolyData* segmented, const std::string& path)
{
  vtkDataArray* faceLabels = segmented->GetCellData()->GetArray("SegmentId");
  std::ofstream out(path);
  // Polygons only (vtkPolyData orders its cells verts, lines, polys, strips), in the file's order.
  const vtkIdType first = segmented->GetNumberOfVerts() + segmented->GetNumberOfLines();
  for (vtkIdType f = first; faceLabels && f < first + segmented->GetNumberOfPolys(); ++f)
  {
    out << static_cast<long long>(faceLabels->GetTuple1(f)) << "\n";
  }
  if (segmented->GetNumberOfStrips() > 0)
  {
    std::cerr << "lps: warning: the .seg file lists the polygons only, not the " << segmented->GetNumberOfStrips()
              << " triangle strips\n";
  }
  out.close();
  if (!faceLabels || !out)
  {
    std::cerr << "lps: error: cannot write '" << path << "'" << (faceLabels ? "" : ": the mesh has no SegmentId")
              << "\n";
    return false;
  }
  return true;
}

} // namespace cli
} // namespace lps
