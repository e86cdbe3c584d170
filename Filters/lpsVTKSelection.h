// Reading picked points from a vtkSelection, shared by the filters that take an optional selection input.
#pragma once

#include <vtkType.h>

#include <vector>

class vtkSelection;

namespace lps
{
namespace adapters
{

/// Appends to ids the point ids of the selection's nodes, in node order. Returns false (ids then partly filled)
/// when a node is not an index selection of points (e.g. cells, a frustum, or values), which the caller reports.
/// ParaView's point picking (Select Points On, then Copy Active Selection) makes such index selections.
bool selectedPointIds(vtkSelection* selection, std::vector<vtkIdType>& ids);

} // namespace adapters
} // namespace lps
