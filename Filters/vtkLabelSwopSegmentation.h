/**
 * @class   vtkLabelSwopSegmentation
 * @brief   Label-swop mesh segmentation from one level of the 3D Laplacian Pyramid Signature.
 *
 * M(v) = S_Level(v); N(v) = max |M(v) − M(u)| over the NumberOfRings-ball around v; D(v) = Σ N(u) exp(−|v−u|²/2σ²)
 * over the same ball; every vertex climbs to its exemplar (a local maximum of D, or of −D in Minima mode); adjacent
 * segments merge, strongest weakest-boundary first, until NumberOfSegments remain. See
 * Filters/Core/LabelSwopSegmentation.h. Output: the input mesh with the point and cell arrays "SegmentId" (labels
 * 0..n−1 by decreasing size; a cell takes the majority label of its points, ties to the smaller label) and the
 * point arrays "LocalVariation" (N) and "Density" (D). The signature array is chosen with SetInputArrayToProcess
 * (default "LPS").
 */
#ifndef vtkLabelSwopSegmentation_h
#define vtkLabelSwopSegmentation_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkLabelSwopSegmentation : public vtkPolyDataAlgorithm
{
public:
  static vtkLabelSwopSegmentation* New();
  vtkTypeMacro(vtkLabelSwopSegmentation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ExemplarModes
  {
    EXEMPLARS_AT_MAXIMA = 0, ///< the paper's literal reading
    EXEMPLARS_AT_MINIMA = 1  ///< its mirror: exemplars in part interiors, weakest boundaries merge first
  };

  ///@{
  /// n, the segments wanted (≥ 1, default 4).
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /// h, the signature level used, 1-based like the paper's δ index (default 15).
  vtkSetMacro(Level, int);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// nr, the ring radius of the variation and density neighbourhoods (≥ 0, default 3).
  vtkSetMacro(NumberOfRings, int);
  vtkGetMacro(NumberOfRings, int);
  ///@}

  ///@{
  /// σ of the density kernel; 0 (default) uses the input's mean edge length (the signature's default σ).
  vtkSetMacro(Sigma, double);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /// EXEMPLARS_AT_MAXIMA or EXEMPLARS_AT_MINIMA.
  vtkSetMacro(ExemplarMode, int);
  vtkGetMacro(ExemplarMode, int);
  ///@}

protected:
  vtkLabelSwopSegmentation();
  ~vtkLabelSwopSegmentation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfSegments = 4;
  int Level = 15;
  int NumberOfRings = 3;
  double Sigma = 0.0;
  int ExemplarMode = EXEMPLARS_AT_MAXIMA;

private:
  vtkLabelSwopSegmentation(const vtkLabelSwopSegmentation&) = delete;
  void operator=(const vtkLabelSwopSegmentation&) = delete;
};

#endif
