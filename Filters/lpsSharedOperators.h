// Robust operators (L, M, A) handed from one filter to the next with the data: vtkLaplacianPyramidSignature
// attaches the ones it built to its output's information, and vtkContextSignature, fed that output, uses them
// instead of building them again while the geometry is still the one they were built on (its GeometryKey). The
// information of a data object is not copied by ShallowCopy or DeepCopy, so only filters fed this very output object
// see them, and any filter in between that makes a new data object drops them.
#pragma once

#include "RobustSignature.h"
#include "lpsVTKMeshConversion.h"

#include <memory>

class vtkPolyData;

namespace lps
{
namespace adapters
{

/// Attaches operators, built on the geometry `key` describes, to output's information (replacing any there).
void attachRobustOperators(
  vtkPolyData* output, std::shared_ptr<const RobustOperators> operators, const GeometryKey& key);

/// Removes attached operators from output's information (before a run that will not attach new ones).
void detachRobustOperators(vtkPolyData* output);

/// The operators attached to input when input's geometry is still the one they were built on, else nullptr.
std::shared_ptr<const RobustOperators> attachedRobustOperators(vtkPolyData* input);

} // namespace adapters
} // namespace lps
