#include "vtkLabelSwopSegmentation.h"

#include "LabelSwopSegmentation.h"
#include "lpsDistributedSurface.h"
#include "lpsVTKMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkCellData.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>

vtkStandardNewMacro(vtkLabelSwopSegmentation);

vtkLabelSwopSegmentation::vtkLabelSwopSegmentation()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
}

int vtkLabelSwopSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  switch (lps::vtk::serialOnly(this, input, "Label-swop segmentation",
    "its exemplar climb and segment merge need the whole mesh (distributing them is not implemented)"))
  {
    case lps::vtk::SerialOnly::Proceed: break;
    case lps::vtk::SerialOnly::PassThrough: output->ShallowCopy(input); return 1;
    case lps::vtk::SerialOnly::Refused: return 0;
  }
  if (this->NumberOfSegments < 1 || this->NumberOfRings < 0 || !(this->Sigma >= 0.0) || !std::isfinite(this->Sigma))
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << ", NumberOfRings " << this->NumberOfRings
                                         << ", Sigma " << this->Sigma
                                         << "; use ≥ 1 segments, ≥ 0 rings and Sigma ≥ 0 (0: the signature's σ).");
    return 0;
  }
  lps::vtk::TriangleMeshView mesh;
  switch (lps::vtk::readSurface(this, input, "the segmentation", mesh))
  {
    case lps::vtk::SurfaceInput::Empty: return 1;
    case lps::vtk::SurfaceInput::Invalid: return 0;
    case lps::vtk::SurfaceInput::Ready: break;
  }
  vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
  signature = signature ? signature : input->GetPointData()->GetArray("LPS");
  if (!signature || signature->GetNumberOfTuples() != input->GetNumberOfPoints())
  {
    vtkErrorMacro("The input has no point signature (default LPS): apply Laplacian Pyramid Signature first.");
    return 0;
  }
  if (this->Level < 1 || this->Level > signature->GetNumberOfComponents())
  {
    vtkErrorMacro("Level is " << this->Level << " but the signature has levels 1.."
                              << signature->GetNumberOfComponents() << "; choose one of those.");
    return 0;
  }
  if (this->NumberOfSegments > input->GetNumberOfPoints())
  {
    vtkErrorMacro("NumberOfSegments is " << this->NumberOfSegments << " but the mesh has only "
                                         << input->GetNumberOfPoints() << " points.");
    return 0;
  }

  const vtkIdType n = input->GetNumberOfPoints();
  std::vector<double> level(static_cast<std::size_t>(n));
  for (vtkIdType i = 0; i < n; ++i)
  {
    level[static_cast<std::size_t>(i)] = signature->GetComponent(i, this->Level - 1);
    if (!std::isfinite(level[static_cast<std::size_t>(i)]))
    {
      vtkErrorMacro("The signature level " << this->Level << " is not finite at point " << i
                                           << ": recompute the signature on a mesh without NaN or Inf coordinates.");
      return 0;
    }
  }
  if (this->GetAbortExecute())
  {
    return 1;
  }
  lps::SegmentationOptions options;
  options.numberOfSegments = this->NumberOfSegments;
  options.numberOfRings = this->NumberOfRings;
  options.mode = this->ExemplarMode == EXEMPLARS_AT_MINIMA ? lps::ExemplarMode::Minima : lps::ExemplarMode::Maxima;
  options.merge = this->MergeCriterion == MERGE_BY_BOUNDARY_DENSITY ? lps::MergeCriterion::BoundaryDensity
                                                                     : lps::MergeCriterion::SignatureWard;
  vtkDataArray* signatureSigma = input->GetFieldData()->GetArray("LPSSigma");
  lps::SegmentationResult result;
  try
  {
    if (this->Sigma > 0.0)
    {
      options.sigma = this->Sigma;
    }
    else if (signatureSigma && signatureSigma->GetNumberOfTuples() == 1 && signatureSigma->GetTuple1(0) > 0.0 &&
      std::isfinite(signatureSigma->GetTuple1(0)))
    {
      options.sigma = signatureSigma->GetTuple1(0);
    }
    else
    {
      options.sigma = lps::meanEdgeLength(
        mesh.positions, mesh.triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles));
    }
    this->UpdateProgress(0.1);
    if (this->GetAbortExecute())
    {
      return 1;
    }
    // The core takes no progress callback: the abort is checked before and after it.
    result = lps::labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, lps::vtk::smpParallelFor());
    if (this->GetAbortExecute())
    {
      return 1;
    }
    this->UpdateProgress(0.9);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Segmentation failed: " << e.what());
    return 0;
  }
  if (result.segments > this->NumberOfSegments)
  {
    vtkWarningMacro("The mesh has " << result.segments << " connected parts, more than the " << this->NumberOfSegments
                                    << " segments asked for: each part keeps at least one segment.");
  }

  // Cell labels, in vtkPolyData's cell order (verts, lines, polys, strips).
  std::vector<std::int64_t> offsets{ 0 }, connectivity;
  for (vtkCellArray* cells : { input->GetVerts(), input->GetLines(), input->GetPolys(), input->GetStrips() })
  {
    if (!cells)
    {
      continue;
    }
    auto it = vtkSmartPointer<vtkCellArrayIterator>::Take(cells->NewIterator());
    for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
    {
      vtkIdType size;
      const vtkIdType* ids;
      it->GetCurrentCell(size, ids);
      connectivity.insert(connectivity.end(), ids, ids + size);
      offsets.push_back(static_cast<std::int64_t>(connectivity.size()));
    }
  }
  const std::vector<std::int32_t> faceLabels = lps::majorityFaceLabels(offsets, connectivity, result.vertexLabel);

  output->ShallowCopy(input);
  auto pointLabels = vtkSmartPointer<vtkIntArray>::New();
  pointLabels->SetName("SegmentId");
  pointLabels->SetNumberOfTuples(n);
  std::copy(result.vertexLabel.begin(), result.vertexLabel.end(), pointLabels->GetPointer(0));
  auto cellLabels = vtkSmartPointer<vtkIntArray>::New();
  cellLabels->SetName("SegmentId");
  cellLabels->SetNumberOfTuples(static_cast<vtkIdType>(faceLabels.size()));
  std::copy(faceLabels.begin(), faceLabels.end(), cellLabels->GetPointer(0));
  output->GetPointData()->AddArray(pointLabels);
  output->GetPointData()->AddArray(lps::vtk::newDoubleArray("LocalVariation", result.variation.data(), n));
  output->GetPointData()->AddArray(lps::vtk::newDoubleArray("Density", result.density.data(), n));
  output->GetCellData()->AddArray(cellLabels);
  output->GetCellData()->SetActiveScalars("SegmentId");
  // ParaView colours by the active point scalars first: clear them so that a new view shows the segments.
  output->GetPointData()->SetActiveAttribute(-1, vtkDataSetAttributes::SCALARS);
  output->GetFieldData()->AddArray(lps::vtk::newDoubleArray("SegmentationSigma", &options.sigma, 1));
  this->UpdateProgress(1.0);
  return 1;
}

void vtkLabelSwopSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfSegments: " << this->NumberOfSegments << "\n";
  os << indent << "Level: " << this->Level << "\n";
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "ExemplarMode: " << (this->ExemplarMode == EXEMPLARS_AT_MINIMA ? "Minima" : "Maxima") << "\n";
  os << indent << "MergeCriterion: "
     << (this->MergeCriterion == MERGE_BY_BOUNDARY_DENSITY ? "BoundaryDensity" : "SignatureWard") << "\n";
}
