#include "vtkSignatureCurves.h"

#include "lpsVTKMeshConversion.h"
#include "lpsVTKSelection.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDataSet.h>
#include <vtkDoubleArray.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkIntArray.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkSelection.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <algorithm>
#include <optional>
#include <string>

vtkStandardNewMacro(vtkSignatureCurves);

vtkSignatureCurves::vtkSignatureCurves()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
}

void vtkSignatureCurves::AddPointId(vtkIdType id)
{
  this->PointIds.push_back(id);
  this->Modified();
}

void vtkSignatureCurves::RemoveAllPointIds()
{
  if (!this->PointIds.empty())
  {
    this->PointIds.clear();
    this->Modified();
  }
}

int vtkSignatureCurves::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkSelection");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

namespace
{
/// The points whose curves are written: those of the selection input when it has one, else pointIds; each checked
/// to be a point of input. False after reporting.
bool curvePoints(vtkAlgorithm* filter, vtkDataSet* input, vtkInformationVector* selectionInput,
  const std::vector<vtkIdType>& pointIds, std::vector<vtkIdType>& ids)
{
  ids = pointIds;
  if (selectionInput->GetNumberOfInformationObjects() > 0)
  {
    ids.clear();
    vtkSelection* selection = vtkSelection::GetData(selectionInput, 0);
    if (!selection || !lps::adapters::selectedPointIds(selection, ids))
    {
      vtkErrorWithObjectMacro(filter,
        "The selection must pick points by id (ParaView: Select Points On, or an ID selection of "
        "points); cell or frustum selections are not supported.");
      return false;
    }
  }
  const vtkIdType n = input->GetNumberOfPoints();
  for (const vtkIdType id : ids)
  {
    if (id < 0 || id >= n)
    {
      vtkErrorWithObjectMacro(
        filter, "Point " << id << " is out of range: the input has " << n << " points (ids 0.." << n - 1 << ").");
      return false;
    }
  }
  return true;
}
} // namespace

int vtkSignatureCurves::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (!input || !output)
  {
    vtkErrorMacro("The input is not a vtkDataSet or the output not a vtkTable.");
    return 0;
  }
  vtkDataArray* signature = this->GetInputArrayToProcess(0, inputVector);
  if (!signature)
  {
    signature = input->GetPointData()->GetArray("LPS"); // no (or an empty) array selection: the default
  }
  if (!signature)
  {
    vtkErrorMacro("The input has no point signature array (default LPS): apply Laplacian Pyramid Signature (or "
                  "HKS/WKS) first, or choose the array with SetInputArrayToProcess.");
    return 0;
  }
  if (!lps::adapters::isPointArrayOf(this, signature, input))
  {
    return 0;
  }

  std::vector<vtkIdType> ids;
  if (!curvePoints(this, input, inputVector[1], this->PointIds, ids))
  {
    return 0;
  }

  // A robust LPS holds S_k+ and S_k- side by side: its level k is their sum, as its pictures and the best view read
  // it (field data LPSRobust, Algorithms/RobustSignature.h).
  const std::optional<double> robustRecord = lps::adapters::fieldRecord(input->GetFieldData(), "LPSRobust");
  const bool robust = robustRecord && *robustRecord != 0.0 && signature->GetName() &&
    std::string(signature->GetName()) == "LPS" && signature->GetNumberOfComponents() % 2 == 0;
  const int m = robust ? signature->GetNumberOfComponents() / 2 : signature->GetNumberOfComponents();
  const auto valueOf = [&](vtkIdType id, int k) {
    return robust ? signature->GetComponent(id, 2 * k) + signature->GetComponent(id, 2 * k + 1)
                  : signature->GetComponent(id, k);
  };
  auto level = vtkSmartPointer<vtkIntArray>::New();
  level->SetName("Level");
  level->SetNumberOfTuples(m);
  for (int k = 0; k < m; ++k)
  {
    level->SetValue(k, k + 1);
  }
  output->AddColumn(level);

  std::vector<vtkIdType> written;
  for (const vtkIdType id : ids)
  {
    if (std::find(written.begin(), written.end(), id) != written.end())
    {
      continue;
    }
    written.push_back(id);
    auto curve = vtkSmartPointer<vtkDoubleArray>::New();
    curve->SetName(("Point " + std::to_string(id)).c_str());
    curve->SetNumberOfTuples(m);
    for (int k = 0; k < m; ++k)
    {
      curve->SetValue(k, valueOf(id, k));
    }
    output->AddColumn(curve);
  }
  if (written.empty())
  {
    vtkWarningMacro("No points: set Point Ids, or pick points (Select Points On) and copy the selection into the "
                    "Selection input. The table holds only the Level column.");
  }
  return 1;
}

void vtkSignatureCurves::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointIds: " << this->PointIds.size() << "\n";
}
