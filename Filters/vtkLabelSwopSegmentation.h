/**
 * @class   vtkLabelSwopSegmentation
 * @brief   Label-swop mesh segmentation from one level of the 3D Laplacian Pyramid Signature.
 *
 * M(v) = S_Level(v); N(v) = max |M(v) − M(u)| over the NumberOfRings-ball around v; D(v) = Σ N(u) exp(−|v−u|²/2σ²)
 * over the same ball; every vertex climbs to its exemplar (a local minimum of D by default, or a local maximum in
 * the paper's literal Maxima reading); adjacent segments merge until NumberOfSegments remain, by the least Ward cost
 * of their mean M (default) or by the paper's boundary density rule. The cells take the majority label of their
 * points (ties to the smaller label); with BoundaryReach > 0 (default 0.16) the boundaries then move to short paths
 * along concave creases (Algorithms/SegmentBoundaries.h), and with ConnectSegments (default) each segment's
 * polygons are made one edge-connected piece (Algorithms/ConnectedSegments.h); the points take the majority label
 * of their polygons. See Algorithms/LabelSwopSegmentation.h, and Documentation/segmentation.md for the measured
 * comparison. Output: the input mesh with the point and cell arrays "SegmentId" (labels 0..n−1 by decreasing vertex
 * count) and the point arrays "LocalVariation" (N) and "Density" (D). The signature array is chosen with
 * SetInputArrayToProcess (default "LPS").
 */
#ifndef vtkLabelSwopSegmentation_h
#define vtkLabelSwopSegmentation_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>
#include <vector>

class vtkMultiProcessController;

namespace lps
{
struct SegmentationOptions;
}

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

  enum MergeCriteria
  {
    MERGE_BY_SIGNATURE_WARD = 0,  ///< the pair whose union least increases the within-segment variance of M
    MERGE_BY_BOUNDARY_DENSITY = 1 ///< the paper's step 4: the pair with the strongest weakest-boundary vertex
  };

  ///@{
  /// n, the segments wanted (≥ 1, default 4).
  vtkSetMacro(NumberOfSegments, int);
  vtkGetMacro(NumberOfSegments, int);
  ///@}

  ///@{
  /// h, the signature level used, 1-based like the paper's δ index (default DefaultLevel: chosen by
  /// cross-validation on the Princeton benchmark with the merge's part cues, see Documentation/segmentation.md).
  static constexpr int DefaultLevel = 7;
  vtkSetMacro(Level, int);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// The level k used when the input's LPS is the robust signature (field data LPSRobust = 1): M(v) = S_k⁺ + S_k⁻,
  /// the magnitude of the robust band k as S_k = |δ_k| is the paper's (1..16, the robust signature's levels).
  /// Default: chosen by cross-validation on the Princeton benchmark (Documentation/segmentation.md).
  static constexpr int DefaultRobustLevel = 4;
  /// The short-cut rule's exponent p (ShortCutExponent), chosen by leave-one-category-out cross-validation on the
  /// Princeton benchmark (Documentation/segmentation.md).
  static constexpr double DefaultShortCutExponent = 2.0;
  /// The crease weight c (CreaseWeight), chosen with the short-cut exponent by the same cross-validation.
  static constexpr double DefaultCreaseWeight = 6.0;
  /// The crease factor w (CreaseFactor), chosen by leave-one-category-out cross-validation with the other defaults.
  static constexpr double DefaultCreaseFactor = 0.1;
  vtkSetMacro(RobustLevel, int);
  vtkGetMacro(RobustLevel, int);
  ///@}

  ///@{
  /// nr, the ring radius of the variation and density neighbourhoods (≥ 0, default DefaultNumberOfRings = 3).
  static constexpr int DefaultNumberOfRings = 3;
  vtkSetMacro(NumberOfRings, int);
  vtkGetMacro(NumberOfRings, int);
  ///@}

  ///@{
  /// σ of the density kernel; 0 (default) uses the signature's σ (the input's field data LPSSigma), or the mean
  /// edge length when that is absent (the signature's default σ).
  vtkSetMacro(Sigma, double);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /// EXEMPLARS_AT_MINIMA (default) or EXEMPLARS_AT_MAXIMA.
  vtkSetClampMacro(ExemplarMode, int, EXEMPLARS_AT_MAXIMA, EXEMPLARS_AT_MINIMA);
  vtkGetMacro(ExemplarMode, int);
  ///@}

  ///@{
  /// MERGE_BY_SIGNATURE_WARD (default) or MERGE_BY_BOUNDARY_DENSITY.
  vtkSetClampMacro(MergeCriterion, int, MERGE_BY_SIGNATURE_WARD, MERGE_BY_BOUNDARY_DENSITY);
  vtkGetMacro(MergeCriterion, int);
  ///@}

  ///@{
  /// c ≥ 0: the Ward cost of merging two segments becomes n_a n_b / (n_a + n_b) · ((μ_a − μ_b)² / V + c θ̄), θ̄ the
  /// mean concave dihedral angle (radians) over the mesh edges that cross their common boundary and V the variance
  /// of the climb's segment means, so that parts meeting at concave creases merge last. 0: the plain Ward cost.
  /// Default DefaultCreaseWeight, chosen by cross-validation. Ignored by MERGE_BY_BOUNDARY_DENSITY.
  vtkSetMacro(CreaseWeight, double);
  vtkGetMacro(CreaseWeight, double);
  ///@}

  ///@{
  /// w ≥ 0: the Ward cost (with the crease and short-cut terms) is multiplied by (1 + w θ̄ / θ̂) / (1 + w), θ̄ the
  /// mean concave dihedral angle over the mesh edges that cross the common boundary and θ̂ the same over every
  /// boundary between the climb's segments, so that a boundary along a crease costs more in proportion however much
  /// the signatures differ (a box on a cylinder comes off at their crease, not at a disc on a flat face).
  /// 0: no factor. Default DefaultCreaseFactor, chosen by cross-validation. Ignored by MERGE_BY_BOUNDARY_DENSITY.
  vtkSetMacro(CreaseFactor, double);
  vtkGetMacro(CreaseFactor, double);
  ///@}

  ///@{
  /// p ≥ 0, the short-cut rule: the Ward cost is multiplied by (√min(n_a, n_b) / ℓ_ab)^p, n the segments' vertex
  /// counts and ℓ_ab the total length of the mesh edges that cross their common boundary. A part joined to the
  /// rest by a narrow neck (a leg, an arm, a handle) then merges after patches that share a long boundary.
  /// 0: the plain Ward cost. Default DefaultShortCutExponent, chosen by cross-validation. Ignored by
  /// MERGE_BY_BOUNDARY_DENSITY.
  vtkSetMacro(ShortCutExponent, double);
  vtkGetMacro(ShortCutExponent, double);
  ///@}

  ///@{
  /// k ≥ 0: up to k limbs (legs, tails, fingers, handles: each protrusion from its tip to where its cross-section
  /// widens into the body, found by the shape's geodesic distances, Algorithms/LimbRegions.h), and never more than
  /// NumberOfSegments − 1, are kept apart by the merge: merges across a limb's root come after all others, so a
  /// smooth leg whose signature matches the body's still comes off at its root. 0: the signature and creases alone.
  /// Default DefaultMaximumLimbs, chosen by cross-validation. Ignored by MERGE_BY_BOUNDARY_DENSITY. A distributed run
  /// gathers the whole mesh on process 0 to find the limbs (as the robust Context does); 0 avoids that.
  static constexpr int DefaultMaximumLimbs = 6;
  vtkSetMacro(MaximumLimbs, int);
  vtkGetMacro(MaximumLimbs, int);
  ///@}

  ///@{
  /// On (default): every segment is one edge-connected piece of faces. The cell labels of each segment's smaller
  /// pieces (islands) join the neighbouring segment they share the longest boundary with, and the point labels
  /// follow the cells (the majority of each point's polygons). Off: the cells take the majority of their points'
  /// labels, which can leave islands.
  vtkSetMacro(ConnectSegments, vtkTypeBool);
  vtkGetMacro(ConnectSegments, vtkTypeBool);
  vtkBooleanMacro(ConnectSegments, vtkTypeBool);
  ///@}

  ///@{
  /// R in [0, 1], a fraction of √(surface area): after the merge, segment boundaries may move up to R to where they
  /// are short and follow concave creases (an alpha-expansion over the face labels, SegmentBoundaries.h); 0: off.
  /// Default DefaultBoundaryReach, chosen on the Princeton benchmark (Documentation/segmentation.md).
  static constexpr double DefaultBoundaryReach = 0.16;
  vtkSetMacro(BoundaryReach, double);
  vtkGetMacro(BoundaryReach, double);
  ///@}

  ///@{
  /// κ > 0: how much a boundary's length (cheaper along concave creases) costs against moving it away from where
  /// the merge put it; a boundary moves up to about R √(2κ). Used when BoundaryReach > 0 (default
  /// DefaultBoundarySmoothness).
  static constexpr double DefaultBoundarySmoothness = 2.0;
  vtkSetMacro(BoundarySmoothness, double);
  vtkGetMacro(BoundarySmoothness, double);
  ///@}

  ///@{
  /// The processes a partitioned mesh is spread over; default: the global controller (pvbatch's MPI controller).
  /// Distributed, each process climbs on its own vertices (with an nr-ring halo) and one process merges the small
  /// segment graph; ties are broken by GlobalIds, so ids equal to the serial point ids give the serial result.
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Whether the last serial run reused the mesh's topology and one-rings of the run before (the same geometry:
  /// another n, level or rings costs no rebuild).
  vtkGetMacro(ReusedOperators, bool);

protected:
  vtkLabelSwopSegmentation();
  ~vtkLabelSwopSegmentation() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The segment, ring, σ, crease and boundary-smoothing properties in range; false after reporting.
  bool CheckParameters();

  /// level: signature level Level at each point, all finite (serial: NumberOfSegments ≤ points); false after reporting.
  bool ReadSignatureLevel(
    vtkPolyData* input, vtkInformationVector** inputVector, bool distributed, std::vector<double>& level);

  /// The core's options from the properties; σ: Sigma, else field data LPSSigma, else 0 (the mean edge length).
  lps::SegmentationOptions SegmentationOptionsOf(vtkPolyData* input);

  int NumberOfSegments = 4;
  int Level = DefaultLevel;
  int RobustLevel = DefaultRobustLevel;
  int NumberOfRings = DefaultNumberOfRings;
  double Sigma = 0.0;
  int ExemplarMode = EXEMPLARS_AT_MINIMA;
  int MergeCriterion = MERGE_BY_SIGNATURE_WARD;
  double CreaseWeight = DefaultCreaseWeight;
  double CreaseFactor = DefaultCreaseFactor;
  double ShortCutExponent = DefaultShortCutExponent;
  int MaximumLimbs = DefaultMaximumLimbs;
  double BoundaryReach = DefaultBoundaryReach;
  double BoundarySmoothness = DefaultBoundarySmoothness;
  vtkTypeBool ConnectSegments = 1;
  vtkMultiProcessController* Controller = nullptr;
  bool ReusedOperators = false;

private:
  struct OperatorCache;
  std::unique_ptr<OperatorCache> Cache;

  vtkLabelSwopSegmentation(const vtkLabelSwopSegmentation&) = delete;
  void operator=(const vtkLabelSwopSegmentation&) = delete;
};

#endif
