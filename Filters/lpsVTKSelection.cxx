#include "lpsVTKSelection.h"

#include <vtkAbstractArray.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkVariant.h>

namespace lps
{
namespace adapters
{

bool selectedPointIds(vtkSelection* selection, std::vector<vtkIdType>& ids)
{
  for (unsigned int k = 0; k < selection->GetNumberOfNodes(); ++k)
  {
    vtkSelectionNode* node = selection->GetNode(k);
    if (node->GetContentType() != vtkSelectionNode::INDICES || node->GetFieldType() != vtkSelectionNode::POINT)
    {
      return false;
    }
    vtkAbstractArray* list = node->GetSelectionList();
    for (vtkIdType i = 0; list && i < list->GetNumberOfValues(); ++i)
    {
      ids.push_back(static_cast<vtkIdType>(list->GetVariantValue(i).ToLongLong()));
    }
  }
  return true;
}

} // namespace adapters
} // namespace lps
