/**
 * @class   vtkSignatureMatcher
 * @brief   Point-correspondence candidates by the χ² distance of (context) signatures.
 *
 * Input port 0: the target mesh; input port 1 (optional): the source mesh (without it the source is the target);
 * input port 2 (optional): a vtkSelection of source points (index selections of points, as ParaView's point
 * picking makes), which then replaces SourcePointId(s).
 * For each source point (SourcePointIds, or SourcePointId when that list is empty) the χ² distance
 * Σ (h1 − h2)² / (h1 + h2) (a 0/0 term counts 0) from its signature to every target vertex is computed, then the
 * best NumberOfCandidates after merging: vertices are walked in increasing distance and any vertex closer than
 * MergeDistanceFactor × the target's mean edge length to a kept candidate is dropped. On the same mesh (no source
 * input) the source point and every vertex within ExclusionRadius × √(surface area) of it along mesh edges are
 * excluded, unless IncludeSource is on (then nothing is excluded): otherwise the best candidates are the source's
 * own neighbours, whose signatures differ least, instead of similar places elsewhere such as the mirror point of a
 * symmetric shape (the paper's Fig. 6(a)).
 *
 * Output port 0: the target mesh with the point array "ChiSquareDistance" (one component per source point).
 * Output port 1: the candidates as points (with vertex cells) with the arrays "PointId", "ChiSquareDistance",
 * "Rank" (1 = best) and "SourcePointId". The signature is chosen with SetInputArrayToProcess (default
 * "ContextLPS", on both inputs).
 */
#ifndef vtkSignatureMatcher_h
#define vtkSignatureMatcher_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <vector>

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkSignatureMatcher : public vtkPolyDataAlgorithm
{
public:
  static vtkSignatureMatcher* New();
  vtkTypeMacro(vtkSignatureMatcher, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The source mesh (input port 1); without it the target is its own source.
  void SetSourceConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSourceData(vtkDataObject* source) { this->SetInputData(1, source); }

  /// Source points as a selection (input port 2), e.g. ParaView's picked points.
  void SetSelectionConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }

  ///@{
  /// The source point, used when SourcePointIds is empty (default 0).
  vtkSetMacro(SourcePointId, vtkIdType);
  vtkGetMacro(SourcePointId, vtkIdType);
  ///@}

  ///@{
  /// Several source points at once (landmark sets).
  void AddSourcePointId(vtkIdType id);
  void RemoveAllSourcePointIds();
  int GetNumberOfSourcePointIds() const { return static_cast<int>(this->SourcePointIds.size()); }
  ///@}

  ///@{
  /// k, candidates per source point (≥ 1, default 3).
  static constexpr int DefaultNumberOfCandidates = 3;
  vtkSetMacro(NumberOfCandidates, int);
  vtkGetMacro(NumberOfCandidates, int);
  ///@}

  ///@{
  /// ε = MergeDistanceFactor × mean edge length of the target (≥ 0, default 10).
  static constexpr double DefaultMergeDistanceFactor = 10.0;
  vtkSetMacro(MergeDistanceFactor, double);
  vtkGetMacro(MergeDistanceFactor, double);
  ///@}

  ///@{
  /// On the same mesh, may the source point and its neighbourhood be candidates (default off)? On, nothing is
  /// excluded and ExclusionRadius is not used.
  vtkSetMacro(IncludeSource, bool);
  vtkGetMacro(IncludeSource, bool);
  vtkBooleanMacro(IncludeSource, bool);
  ///@}

  ///@{
  /// On the same mesh, the radius of the neighbourhood of the source left out of the candidates: vertices within
  /// ExclusionRadius × √(total surface area) of the source along mesh edges (Dijkstra) are skipped, so the radius
  /// does not depend on the scale or the resolution of the mesh. 0 excludes the source point alone. Range: finite,
  /// ≥ 0; default DefaultExclusionRadius = 0.05. Measured on the re-meshed TOSCA neutral poses (wolf0_r,
  /// centaur0_r, horse0_r; 600 random sources each; Context 3DLPS with the defaults), the first candidate lies
  /// within 0.05 √area of the mirror vertex for 30% of the sources at radius 0, 41% at 0.02, 48% from 0.04 to
  /// 0.075 and 46% at 0.1; 0.05 is the smallest radius of that plateau at which no first candidate lies within
  /// 0.05 √area of the source itself (larger radii also hide the mirror of sources near the symmetry plane).
  /// On the held-out cat0_r: 29% at 0, 46% at 0.05. Ignored across two meshes and when IncludeSource is on.
  vtkSetMacro(ExclusionRadius, double);
  vtkGetMacro(ExclusionRadius, double);
  ///@}

  static constexpr double DefaultExclusionRadius = 0.05;

  ///@{
  /// On the same mesh, with the robust context and its handedness values (field data ContextHandedness > 0): match
  /// each source against the handedness of its mirror image, χ⁺ and χ⁻ of every scale swapped (a reflection swaps
  /// them), so that the candidates are its symmetric counterparts (the paper's Fig. 6a) rather than same-side
  /// neighbours, which handedness tells apart from the mirror twin by design (default on). Off: the source's own
  /// handedness. Ignored across two meshes (there handedness tells a left part from a right one) and for other
  /// signatures.
  vtkSetMacro(MirrorHandedness, bool);
  vtkGetMacro(MirrorHandedness, bool);
  vtkBooleanMacro(MirrorHandedness, bool);
  ///@}

  /// Whether the last run reused the target's mesh, mean edge, area and one-rings of the run before (the same
  /// geometry: another query, candidate count or radius costs no rebuild).
  vtkGetMacro(ReusedGeometry, bool);

protected:
  vtkSignatureMatcher();
  ~vtkSignatureMatcher() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// NumberOfCandidates, MergeDistanceFactor and ExclusionRadius in range; false after reporting.
  bool CheckParameters();

  vtkIdType SourcePointId = 0;
  std::vector<vtkIdType> SourcePointIds;
  int NumberOfCandidates = DefaultNumberOfCandidates;
  double MergeDistanceFactor = DefaultMergeDistanceFactor;
  bool IncludeSource = false;
  double ExclusionRadius = DefaultExclusionRadius;
  bool MirrorHandedness = true;
  bool ReusedGeometry = false;

private:
  struct GeometryCache;
  std::unique_ptr<GeometryCache> Cache;

  vtkSignatureMatcher(const vtkSignatureMatcher&) = delete;
  void operator=(const vtkSignatureMatcher&) = delete;
};

#endif
