/**
 * @class   vtkLaplacianPyramidSignature
 * @brief   Per-vertex 3D Laplacian Pyramid Signature (3DLPS) of a triangle mesh.
 *
 * For k = 1..NumberOfLevels: C ← G·C (Gaussian smoothing over a Euclidean 3σ ball, G built once on the input);
 * δ_k = C − Σ w_ij C_j / Σ w_ij with cotangent weights on the current C; S_k = |δ_k|; C ← C − δ_k.
 * σ = SigmaFactor × the input's mean edge length, or Sigma when Sigma > 0. Before it builds G, the filter warns
 * when G would need over half of the machine's memory or the levels over a minute (SignatureCost.h).
 *
 * Output: the input mesh with all its arrays, plus the point array "LPS" (NumberOfLevels components, double),
 * optionally "LPSDelta" (3 × NumberOfLevels components: δ_1x, δ_1y, δ_1z, δ_2x, ...), and the field data
 * "LPSSigma" (σ used) and "LPSScale" (the length S was divided by; 1 without ScaleNormalization).
 * Polygons with more than 3 corners and triangle strips are split into triangles for the computation (the output
 * keeps the input's cells); lines and vertices are ignored with a warning. The algorithm lives in
 * Algorithms/LaplacianPyramidSignature.h.
 *
 * The topology, the mean edge length and G are kept between runs and reused while the input's points and cells
 * (their MTimes and sizes), σ and GaussianWeights stay the same: changing NumberOfLevels, LaplacianWeights,
 * ScaleNormalization or OutputDeltaCoordinates re-runs only the levels. G holds about 8·n·(neighbours in 3σ) bytes
 * of 12 bytes each; ReleaseOperatorCache() frees it.
 *
 * Distributed (pvbatch/pvserver under mpiexec, the mesh partitioned by D3): when several processes of Controller
 * hold cells, each computes the rows of the vertices it owns and, per level, exchanges only the values of its halo
 * (the vertices within 3σ and the 1-rings of its own), which gives every vertex the serial run's values up to
 * summation order. Vertices are matched across processes by the GlobalIds point attribute, or by their exact
 * coordinates when there is none. GaussianWeights Updated is refused there, and G is not kept between runs.
 *
 * Robust (on by default; off: the paper's signature above): the resolution-robust signature of
 * Algorithms/RobustSignature.h, which wins every measured use (Documentation/robustness.md, "Which mode, where"), whose
 * scales are fractions of the surface area A, so that the same shape gives nearly the same values at any triangulation
 * and resolution: RobustNumberOfLevels implicit heat steps C_k = (M + tL)^{-1} M C_{k-1}, t = RobustDiffusionFactor × A
 * (cotangent stiffness L, lumped mass M, one sparse factorisation, no eigendecomposition); h_k = (C_{k-1} − C_k)·n_k
 * / √A; "LPS" then holds 2 × RobustNumberOfLevels components S1+, S1-, S2+, ... = max(h_k, 0), max(−h_k, 0).
 * NumberOfLevels, SigmaFactor, Sigma, GaussianWeights, LaplacianWeights and ScaleNormalization do not apply (set
 * away from their defaults, a warning says so). Boundary loops up to RobustHoleCapPerimeter × √A are capped first.
 * Field data: "LPSRobust" (1; absent in the default mode), "LPSDiffusionTimes" (t_k / A per level), "LPSSigma" (√(2t),
 * the width of the Gaussian one step smooths like, mesh units), "LPSScale" (√A) and "LPSHoleCaps" (caps, their longest
 * rim). A mesh spread over several processes is gathered whole onto process 0, computed there as in a serial run,
 * and each process gets its rows back (Algorithms/GatheredSurface.h): the serial values, at one process's cost.
 * Documentation/robustness.md has the measurements that chose the defaults.
 * L and M are kept between runs as G is (while the points and cells stay the same), and the output carries them
 * (about 100 bytes per vertex) for a robust vtkContextSignature fed this output, which then does not build them again.
 */
#ifndef vtkLaplacianPyramidSignature_h
#define vtkLaplacianPyramidSignature_h

#include "vtkLaplacianPyramidFiltersModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <memory>

class vtkMultiProcessController;

namespace lps
{
struct SignatureOptions;
namespace adapters
{
struct TriangleMeshView;
}
}

class VTKLAPLACIANPYRAMIDFILTERS_EXPORT vtkLaplacianPyramidSignature : public vtkPolyDataAlgorithm
{
public:
  static vtkLaplacianPyramidSignature* New();
  vtkTypeMacro(vtkLaplacianPyramidSignature, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum GaussianWeightsModes
  {
    GAUSSIAN_FIXED = 0,  ///< G built once on the input positions (default)
    GAUSSIAN_UPDATED = 1 ///< G rebuilt on the current positions at every level (blurring mean shift)
  };

  enum LaplacianWeightsModes
  {
    LAPLACIAN_UPDATED = 0, ///< cotangent weights on the current positions of each level (default)
    LAPLACIAN_FIXED = 1    ///< cotangent weights once, on the input positions
  };

  enum ScaleNormalizations
  {
    NORMALIZATION_NONE = 0,
    NORMALIZATION_MEAN_EDGE_LENGTH = 1,
    NORMALIZATION_SQRT_AREA = 2
  };

  ///@{
  /// Number of pyramid levels m (≥ 1, default DefaultNumberOfLevels = 30).
  static constexpr int DefaultNumberOfLevels = 30;
  vtkSetMacro(NumberOfLevels, int);
  vtkGetMacro(NumberOfLevels, int);
  ///@}

  ///@{
  /// σ = SigmaFactor × mean edge length of the input (> 0, default DefaultSigmaFactor = 1), unless Sigma > 0.
  static constexpr double DefaultSigmaFactor = 1.0;
  vtkSetMacro(SigmaFactor, double);
  vtkGetMacro(SigmaFactor, double);
  ///@}

  ///@{
  /// Absolute σ in the mesh's units; 0 (default) means "use SigmaFactor".
  vtkSetMacro(Sigma, double);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /// GAUSSIAN_FIXED (default) or GAUSSIAN_UPDATED.
  vtkSetMacro(GaussianWeights, int);
  vtkGetMacro(GaussianWeights, int);
  void SetGaussianWeightsToFixed() { this->SetGaussianWeights(GAUSSIAN_FIXED); }
  void SetGaussianWeightsToUpdated() { this->SetGaussianWeights(GAUSSIAN_UPDATED); }
  ///@}

  ///@{
  /// LAPLACIAN_UPDATED (default) or LAPLACIAN_FIXED.
  vtkSetMacro(LaplacianWeights, int);
  vtkGetMacro(LaplacianWeights, int);
  void SetLaplacianWeightsToUpdated() { this->SetLaplacianWeights(LAPLACIAN_UPDATED); }
  void SetLaplacianWeightsToFixed() { this->SetLaplacianWeights(LAPLACIAN_FIXED); }
  ///@}

  ///@{
  /// Divide S (and δ) by the input's mean edge length or √(surface area); NORMALIZATION_NONE by default.
  vtkSetMacro(ScaleNormalization, int);
  vtkGetMacro(ScaleNormalization, int);
  void SetScaleNormalizationToNone() { this->SetScaleNormalization(NORMALIZATION_NONE); }
  void SetScaleNormalizationToMeanEdgeLength() { this->SetScaleNormalization(NORMALIZATION_MEAN_EDGE_LENGTH); }
  void SetScaleNormalizationToSqrtArea() { this->SetScaleNormalization(NORMALIZATION_SQRT_AREA); }
  ///@}

  ///@{
  /// Also output the δ_k vectors as "LPSDelta" (off by default).
  vtkSetMacro(OutputDeltaCoordinates, bool);
  vtkGetMacro(OutputDeltaCoordinates, bool);
  vtkBooleanMacro(OutputDeltaCoordinates, bool);
  ///@}

  ///@{
  /// The resolution-robust signature (on by default); off: the paper's (see the class description).
  vtkSetMacro(Robust, bool);
  vtkGetMacro(Robust, bool);
  vtkBooleanMacro(Robust, bool);
  ///@}

  ///@{
  /// Robust mode: the number of heat steps m (≥ 1, default 16); "LPS" gets 2m components.
  vtkSetMacro(RobustNumberOfLevels, int);
  vtkGetMacro(RobustNumberOfLevels, int);
  ///@}

  ///@{
  /// Robust mode: the time of one heat step as a fraction of the surface area (> 0, default 1e-4).
  vtkSetMacro(RobustDiffusionFactor, double);
  vtkGetMacro(RobustDiffusionFactor, double);
  ///@}

  ///@{
  /// Robust mode: boundary loops up to this length, as a fraction of √area, are capped before the heat steps
  /// (≥ 0, default lps::DefaultHoleCapPerimeter; 0: none): a hole then changes the signature only on its own
  /// missing surface (Algorithms/HoleCaps.h). Longer boundaries, an open cup's mouth, stay open.
  vtkSetMacro(RobustHoleCapPerimeter, double);
  vtkGetMacro(RobustHoleCapPerimeter, double);
  ///@}

  ///@{
  /// Wall times of the last run: topology and Gaussian operator build, and the levels (seconds).
  vtkGetMacro(OperatorBuildSeconds, double);
  vtkGetMacro(LevelsSeconds, double);
  ///@}

  /// The levels' time the last serial run of the paper's pyramid estimated before it started (SignatureCost.h, the
  /// estimate its warnings use; seconds, 0 for other runs).
  vtkGetMacro(EstimatedLevelsSeconds, double);

  /// Did the last run reuse the operators of an earlier run (G; in robust mode L and M)? OperatorBuildSeconds then
  /// counts only the fixed cotangents, if any.
  vtkGetMacro(ReusedOperators, bool);

  /// Frees the kept operators; the next run rebuilds them. (Robust mode's L and M also travel with the last output
  /// until the next run replaces it.)
  void ReleaseOperatorCache();

  ///@{
  /// The processes a partitioned mesh is spread over; default: the global controller (pvbatch's MPI controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Of the last distributed run on this process: the vertices it owns, and the halo copies it exchanged.
  vtkGetMacro(OwnedVertices, vtkIdType);
  vtkGetMacro(HaloVertices, vtkIdType);
  ///@}

protected:
  vtkLaplacianPyramidSignature();
  ~vtkLaplacianPyramidSignature() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The properties of the default (non-robust) mode as the core's options; false after reporting one out of range.
  bool CheckParameters(lps::SignatureOptions& options);

  int NumberOfLevels = DefaultNumberOfLevels;
  double SigmaFactor = DefaultSigmaFactor;
  double Sigma = 0.0;
  int GaussianWeights = GAUSSIAN_FIXED;
  int LaplacianWeights = LAPLACIAN_UPDATED;
  int ScaleNormalization = NORMALIZATION_NONE;
  bool OutputDeltaCoordinates = false;
  bool Robust = true;
  int RobustNumberOfLevels = 16;
  double RobustDiffusionFactor = 1e-4;
  double RobustHoleCapPerimeter; // lps::DefaultHoleCapPerimeter, set in the constructor
  double OperatorBuildSeconds = 0.0;
  double LevelsSeconds = 0.0;
  double EstimatedLevelsSeconds = 0.0;
  bool ReusedOperators = false;
  vtkMultiProcessController* Controller = nullptr;
  vtkIdType OwnedVertices = 0;
  vtkIdType HaloVertices = 0;

private:
  /// The robust mode on one process: the operators, the levels, the arrays and their field data.
  int ComputeRobust(const lps::adapters::TriangleMeshView& mesh, vtkPolyData* input, vtkPolyData* output);
  /// RobustNumberOfLevels and RobustDiffusionFactor in range; false after reporting.
  bool CheckRobustParameters();
  /// A warning naming the paper's properties set away from their defaults, which the robust mode does not use.
  void WarnAboutPaperProperties();
  /// The default mode on one process: G from the cache when it still fits, else built and kept, then the levels.
  int ComputeSerial(const lps::adapters::TriangleMeshView& mesh, vtkPolyData* input, vtkPolyData* output,
    const lps::SignatureOptions& options);

  struct OperatorCache;
  std::unique_ptr<OperatorCache> Cache;
  /// Robust mode's L and M, kept as G is and attached to the output for a robust vtkContextSignature.
  struct RobustOperatorCache;
  std::unique_ptr<RobustOperatorCache> RobustCache;

  vtkLaplacianPyramidSignature(const vtkLaplacianPyramidSignature&) = delete;
  void operator=(const vtkLaplacianPyramidSignature&) = delete;
};

#endif
