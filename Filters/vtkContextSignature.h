/**
 * @class   vtkContextSignature
 * @brief   Context 3DLPS: a per-vertex signature averaged over the edge-hop rings 0..NumberOfRings around each vertex.
 *
 * ring_i(v) = the vertices exactly i edge hops from v (ring_0 = {v}); S̄_i = the mean of the input signature over
 * ring_i (an empty ring, on a small component, repeats the last non-empty mean). Output: the input mesh with all
 * its arrays plus the point array "Context<name>" (e.g. "ContextLPS"), m·(NumberOfRings+1) components, ring-major:
 * component i·m + k is ring i, level k + 1. The signature is chosen with SetInputArrayToProcess (default the point
 * array "LPS"); HKS and WKS work too. The algorithm lives in Algorithms/ContextSignature.h.
 *
 * Distributed (the mesh partitioned over several processes of Controller): each process fetches the triangles
 * NumberOfRings − 1 rings beyond its own vertices and the signature of that halo once, then computes its own rows;
 * the result equals the serial run's up to summation order.
 *
 * Robust (on by default; off: the paper's hop rings above): heat averages measured in surface units (Algorithms/
 * RobustSignature.h): D_0 = the signature, D_j = max(0, (M + sL)^{-1} M D_{j−1}) for j = 1..RobustNumberOfScales,
 * s = RobustDiffusionFactor × the surface area (cotangent stiffness L, lumped mass M, one sparse factorisation);
 * D_j averages the signature over a disc of radius about √(4js), weighted by area, whatever the sampling. Scale j ≥ 2
 * of the output is the band between two discs, max(0, j D_j − (j−1) D_{j−1}) (RobustBands, default on; off: D_j).
 * The output array keeps its name, m·(RobustNumberOfScales+1) components, scale-major; field data "ContextRobust"
 * (1), "ContextDiffusionTime" (s / area) and "ContextBands" (1 or 0). NumberOfRings does not apply (set away from its
 * default, a warning says so). Distributed, the mesh and the signature are gathered onto process 0 and computed
 * there (Algorithms/GatheredSurface.h). Pair it with the robust signature (vtkLaplacianPyramidSignature::Robust): a
 * signature whose field data says the other mode is refused with an error. Documentation/robustness.md measures the
 * pair. Fed the robust signature's output directly, it uses the L and M that filter built (they travel with its output
 * while its points and cells are unchanged) instead of building them again.
 */
#ifndef vtkContextSignature_h
#define vtkContextSignature_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for the ring cache

class vtkMultiProcessController;

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkContextSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkContextSignature* New();
  vtkTypeMacro(vtkContextSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// nr, the outermost ring (≥ 0, default DefaultNumberOfRings = 10, the paper's).
  static constexpr int DefaultNumberOfRings = 10;
  vtkSetMacro(NumberOfRings, int);
  vtkGetMacro(NumberOfRings, int);
  ///@}

  ///@{
  /// Heat averages in surface units (on by default); off: the paper's hop rings (see the class description).
  vtkSetMacro(Robust, bool);
  vtkGetMacro(Robust, bool);
  vtkBooleanMacro(Robust, bool);
  ///@}

  ///@{
  /// Robust mode: the number of averaging scales nr (≥ 0, default DefaultRobustNumberOfScales = 10); the output gets
  /// m·(nr+1) components.
  static constexpr int DefaultRobustNumberOfScales = 10;
  vtkSetMacro(RobustNumberOfScales, int);
  vtkGetMacro(RobustNumberOfScales, int);
  ///@}

  ///@{
  /// Robust mode: the time of one averaging step as a fraction of the surface area (> 0, default 4e-3).
  vtkSetMacro(RobustDiffusionFactor, double);
  vtkGetMacro(RobustDiffusionFactor, double);
  ///@}

  ///@{
  /// Robust mode: boundary loops up to this length, as a fraction of √area, are capped before the averages
  /// (≥ 0, default lps::DefaultHoleCapPerimeter; 0: none), a cap's centre holding the mean of its rim's values
  /// (Algorithms/HoleCaps.h). The operators of an upstream robust signature are reused when it capped alike.
  vtkSetMacro(RobustHoleCapPerimeter, double);
  vtkGetMacro(RobustHoleCapPerimeter, double);
  ///@}

  ///@{
  /// Robust mode: scales j ≥ 2 hold the band between the discs j − 1 and j, as hop rings are rings (default on);
  /// off: the discs themselves.
  vtkSetMacro(RobustBands, bool);
  vtkGetMacro(RobustBands, bool);
  vtkBooleanMacro(RobustBands, bool);
  ///@}

  ///@{
  /// Robust mode: the averaging steps on a coarse space of aggregates this far apart, as a fraction of √area
  /// (≥ 0, default 0.015): within 1–3% of the exact averages at a fraction of the cost
  /// (Algorithms/CoarseHeatSpace.h); 0: the exact steps on the vertices (one more sparse factorisation).
  vtkSetMacro(RobustCoarseSpacing, double);
  vtkGetMacro(RobustCoarseSpacing, double);
  ///@}

  ///@{
  /// Robust mode: two more values per scale that a reflection swaps (default on): the handedness
  /// χ = n·(∇f × ∇g) of the signature's bulges and hollows, each averaged (Algorithms/Handedness.h), split into
  /// max(χ, 0) and max(−χ, 0). The signature and its context do not change under a reflection, so without it the
  /// left and the right of a symmetric shape look alike. The output gets (m + 2)(nr + 1) components.
  vtkSetMacro(RobustHandedness, bool);
  vtkGetMacro(RobustHandedness, bool);
  vtkBooleanMacro(RobustHandedness, bool);
  ///@}

  ///@{
  /// Robust mode: the handedness values' area-weighted mean as a multiple of the signature's (≥ 0, default 1).
  vtkSetMacro(RobustHandednessWeight, double);
  vtkGetMacro(RobustHandednessWeight, double);
  ///@}

  ///@{
  /// The processes a partitioned mesh is spread over; default: the global controller (pvbatch's MPI controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  /// Did the last robust run use the L and M attached to its input by a robust vtkLaplacianPyramidSignature?
  vtkGetMacro(ReusedRobustOperators, bool);

  /// Whether the last run of the paper's context reused the one-rings of the run before (the same geometry).
  vtkGetMacro(ReusedRings, bool);

  ///@{
  /// Of the last distributed run on this process: the vertices it owns, and the halo copies it fetched.
  vtkGetMacro(OwnedVertices, vtkIdType);
  vtkGetMacro(HaloVertices, vtkIdType);
  ///@}

protected:
  vtkContextSignature();
  ~vtkContextSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int NumberOfRings = DefaultNumberOfRings;
  bool Robust = true;
  int RobustNumberOfScales = DefaultRobustNumberOfScales;
  double RobustDiffusionFactor = 4e-3;
  double RobustHoleCapPerimeter; // lps::DefaultHoleCapPerimeter, set in the constructor
  bool RobustBands = true;
  double RobustCoarseSpacing = 0.015;
  bool RobustHandedness = true;
  double RobustHandednessWeight = 1.0;
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType OwnedVertices = 0;
  vtkIdType HaloVertices = 0;
  bool ReusedRobustOperators = false;
  bool ReusedRings = false;

private:
  struct RingCache;
  std::unique_ptr<RingCache> Rings;

  vtkContextSignature(const vtkContextSignature&) = delete;
  void operator=(const vtkContextSignature&) = delete;
};

#endif
