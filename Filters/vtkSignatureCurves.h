/**
 * @class   vtkSignatureCurves
 * @brief   The signature of a few points as curves over the levels: a vtkTable for a line chart (the paper's
 *          Figs. 3 and 4).
 *
 * Input port 0: a data set with a multi-component point signature, chosen with SetInputArrayToProcess (default the
 * point array "LPS"; HKS, WKS or a context signature work too). Input port 1 (optional): a vtkSelection of points
 * (index selections of points, as ParaView's point picking makes), which then replaces PointIds.
 *
 * Output: a vtkTable of m rows, m = the signature's number of components, with the column "Level" (1..m, an int
 * array) and one double column per point, "Point <id>", holding S_1..S_m of that point (for HKS/WKS: the samples).
 * Columns follow the order of the ids; a repeated id gives one column. The input is not modified.
 */
#ifndef vtkSignatureCurves_h
#define vtkSignatureCurves_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkTableAlgorithm.h"

#include <vector>

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkSignatureCurves : public vtkTableAlgorithm
{
public:
  static vtkSignatureCurves* New();
  vtkTypeMacro(vtkSignatureCurves, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The points as a selection (input port 1), e.g. ParaView's picked points.
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /// The points whose curves are output (used when no selection is connected); empty by default.
  void AddPointId(vtkIdType id);
  void RemoveAllPointIds();
  int GetNumberOfPointIds() const { return static_cast<int>(this->PointIds.size()); }
  ///@}

protected:
  vtkSignatureCurves();
  ~vtkSignatureCurves() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::vector<vtkIdType> PointIds;

private:
  vtkSignatureCurves(const vtkSignatureCurves&) = delete;
  void operator=(const vtkSignatureCurves&) = delete;
};

#endif
