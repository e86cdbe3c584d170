#include "vtkContextSignature.h"

#include "ContextSignature.h"
#include "lpsVTKMeshConversion.h"

#include <vtkDataObject.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <cmath>
#include <string>

vtkStandardNewMacro(vtkContextSignature);

vtkContextSignature::vtkContextSignature()
{
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
}

int vtkContextSignature::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("Input or output is not a vtkPolyData.");
    return 0;
  }
  if (this->NumberOfRings < 0)
  {
    vtkErrorMacro("NumberOfRings is " << this->NumberOfRings << "; set it to 0 or more (default 10).");
    return 0;
  }
  lps::vtk::TriangleMeshView mesh;
  switch (lps::vtk::readSurface(this, input, "the context", mesh))
  {
    case lps::vtk::SurfaceInput::Empty: return 1;
    case lps::vtk::SurfaceInput::Invalid: return 0;
    case lps::vtk::SurfaceInput::Ready: break;
  }
  vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
  if (!signature)
  {
    signature = input->GetPointData()->GetArray("LPS"); // no (or an empty) selection: the default
  }
  if (!signature)
  {
    vtkErrorMacro("The input has no point signature array to average (default LPS): apply Laplacian Pyramid "
                  "Signature (or HKS/WKS) first, or choose the array with SetInputArrayToProcess.");
    return 0;
  }
  if (!lps::vtk::isPointArrayOf(this, signature, input))
  {
    return 0;
  }

  const int m = signature->GetNumberOfComponents();
  const vtkIdType n = input->GetNumberOfPoints();
  const std::string name = std::string("Context") + (signature->GetName() ? signature->GetName() : "Signature");
  vtkSmartPointer<vtkDoubleArray> context = lps::vtk::newLargeDoubleArray(name.c_str(), m * (this->NumberOfRings + 1), n);
  std::vector<double> copy;
  const double* values = lps::vtk::contiguousDoubles(signature, copy);
  // A NaN would spread to every vertex whose rings reach it.
  if (!std::all_of(values, values + n * m, [](double v) { return std::isfinite(v); }))
  {
    vtkErrorMacro("The array '" << (signature->GetName() ? signature->GetName() : "")
                                << "' has NaN or infinite values: recompute it on a mesh without NaN or Inf "
                                   "coordinates.");
    return 0;
  }
  try
  {
    const lps::ParallelFor parallel = lps::vtk::smpParallelFor();
    const lps::SparseRows rings = lps::buildOneRings(
      mesh.triangles, lps::buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles, parallel), parallel);
    this->UpdateProgress(0.1);
    if (this->GetAbortExecute())
    {
      return 1;
    }
    lps::contextSignature(rings, &mesh.positions, values, m, this->NumberOfRings, context->GetPointer(0), parallel,
      [this](double f) {
        this->UpdateProgress(0.1 + 0.9 * f);
        return !this->GetAbortExecute();
      });
  }
  catch (const lps::Cancelled&)
  {
    return 1;
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("Context signature failed: " << e.what());
    return 0;
  }
  output->ShallowCopy(input);
  output->GetPointData()->AddArray(context);
  output->GetPointData()->SetActiveScalars(name.c_str()); // the matcher's default
  return 1;
}

void vtkContextSignature::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "NumberOfRings: " << this->NumberOfRings << "\n";
}
