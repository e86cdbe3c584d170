/**
 * @class   vtkBestViewSelector
 * @brief   Best-view selection (the paper's second application): the viewpoint that sees the most of f.
 *
 * U(P) = Σ_{v ∈ F(P)} f(v), F(P) = the vertices visible from P; the filter finds the P of largest U over a sphere
 * of viewpoints. f(v) is chosen by ViewFunction: a level of the point array "LPS" (Level, 1-based), the paper's
 * rank sum (Eq. 9: Σ_i rank(v, i), 0-based ranks, ties share their mean rank), or any point scalar array chosen
 * with SetInputArrayToProcess (component ArrayComponent), e.g. HKS or a curvature.
 *
 * Camera model (fixed, so that answers compare; it is what vtkRenderer::ResetCamera does): c and r = centre and
 * half-diagonal of the input's bounding box; for a unit direction d the camera sits at c + D·d, D = r / sin(θ/2),
 * looks at c, perspective, θ = ViewAngle, square image of ImageSize pixels. The camera is rolled so that the up
 * direction points up in the picture (UpMode: from the mesh by default, or ReferenceUp); when the view looks within
 * 15° along it, or under UP_PRINCIPAL_AXIS, the up vector is the principal axis of the vertices most aligned with
 * ReferenceUp, signed towards it. ViewsFromAbove keeps the viewpoints on the up side.
 *
 * Visibility, two rules (Visibility chooses; the rule used is in the field data BestViewVisibility):
 *  - VISIBILITY_RAY_CAST, exact (Algorithms/RayVisibility.h, a bounding-volume hierarchy, no rendering and no
 *    display): v is visible when it is a corner of some triangle and no triangle without v as a corner meets the
 *    segment from the eye to v before v.
 *  - VISIBILITY_ID_BUFFER, rendered (offscreen, one render window and GL context per RequestData, reused for every
 *    view): the triangles are drawn with unique flat colours (no lighting, no anti-aliasing, depth test on); v is
 *    visible when one of the triangles with v as a corner is what the image shows at v's projected pixel or at one
 *    of its 8 neighbours; vertices at exactly the same position (patch seams) count as one. So a vertex hidden
 *    behind another surface, or whose triangles all lie under pixels won by others (seen edge-on or smaller than a
 *    pixel), is not seen; it agrees with the ray cast on 98.3–98.7 % of the vertex-views of the bundled bunny and
 *    teapot, the disagreements on silhouettes. On a coarse mesh those are a large share of U: the view it chose
 *    scored 0.918 of the best exact U on the bundled teapot (792 vertices, f = rank sum), 0.976 on the bunny
 *    decimated to 501 vertices.
 *  - VISIBILITY_AUTOMATIC (default): the ray cast when the mesh has at most RayCastVertexLimit() = 1000 vertices,
 *    else the ID buffer. Up to there a view's ray cast costs at most about 1 ms, a tenth of an ID-buffer frame
 *    under Xvfb and about a hardware GPU's (under Xvfb the ray cast is the cheaper rule up to 40,000 vertices and
 *    more: set VISIBILITY_RAY_CAST there), and the ID buffer's silhouette misses cost the most.
 *  Under the ray cast, on meshes of at most 512 vertices the seed views are chosen from all vertices (below), so
 *  that the search (with at least one seed view) never ends below the Exhaustive reference.
 *
 * Search: NumberOfCandidateViews evenly spread directions (a subdivided icosahedron for 12, 42, 162, 642, 2562,
 * else a Fibonacci set) and NumberOfSeedViews directions from which the largest f are most visible (an exact ray
 * cast, no rendering), then a pattern search on the sphere from the 3 best, halving its step until it is under
 * SearchTolerance degrees (Algorithms/ViewSphere.h). Exhaustive: only 2562 icosahedron directions, the
 * reference. Top views are often near-ties (within 1 %), so compare scores rather than directions.
 *
 * Output port 0: the input with all its arrays, plus point arrays "Visible" (unsigned char, 1 for the vertices
 * seen from the best view) and "ViewFunction" (f), and field data BestViewPosition, BestViewFocalPoint,
 * BestViewUp (3 components each), BestViewAngle (degrees), BestViewScore (U), ViewsEvaluated and
 * BestViewVisibility (the rule used: VISIBILITY_ID_BUFFER = 1 or VISIBILITY_RAY_CAST = 2).
 * Output port 1: every evaluated viewpoint (camera positions c + D·d, one vertex cell each) with point arrays
 * "ViewScore" (U) and "Candidate" (1 for the evenly spread starting views, 0 for refinement steps).
 *
 * The ID buffer needs an OpenGL context: under X, run with a display (e.g. `xvfb-run -a`). The ray cast needs none.
 *
 * Distributed (pvbatch/pvserver under mpiexec, the mesh partitioned by D3): when several processes of Controller
 * hold cells, the mesh is never gathered. Each process renders the triangles at the vertices it owns with the same
 * camera; the depth buffers are composited (sort-last, the minimum over the processes): a pixel shows a process's
 * triangle where its depth is the smallest. Each process applies the visibility rule to its owned vertices and U
 * is summed over the processes; the camera model, the rank sum and the seed views' ray cast come from global
 * reductions, so every process evaluates the same views in the same order. The views, U and the best view are the
 * serial run's up to the summation order of U (where they can differ: Algorithms/DistributedVisibility.h).
 * The ray cast runs distributed too, and Automatic decides on the whole mesh's vertex count, as the serial run
 * does: the vertex positions (not the triangles) are gathered on every process once; every process casts every
 * vertex's ray against its own triangles and a ray is blocked when it is blocked on some process (one all-reduce of
 * a byte per vertex per view), which is the serial test on the union, so the views are the serial ones.
 * Output port 0: each piece with Visible and ViewFunction at all its points and the same field data on every
 * process; port 1 (the views) on process 0 only, so that ParaView shows it once.
 */
#ifndef vtkBestViewSelector_h
#define vtkBestViewSelector_h

#include "vtkLaplacianPyramidBestViewModule.h"
#include "vtkPolyDataAlgorithm.h"

#include <vector>

class vtkMultiProcessController;

namespace lps
{
class DistributedSurface;
}

class VTKLAPLACIANPYRAMIDBESTVIEW_EXPORT vtkBestViewSelector : public vtkPolyDataAlgorithm
{
public:
  static vtkBestViewSelector* New();
  vtkTypeMacro(vtkBestViewSelector, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum ViewFunctionType
  {
    VIEW_FUNCTION_LEVEL = 0,    ///< f = level Level of the point array LPS (of a robust LPS: S_k⁺ + S_k⁻)
    VIEW_FUNCTION_RANK_SUM = 1, ///< f = Σ_i rank(v, i) over the levels of LPS (Eq. 9)
    VIEW_FUNCTION_ARRAY = 2     ///< f = component ArrayComponent of the array chosen with SetInputArrayToProcess
  };

  enum VisibilityType
  {
    VISIBILITY_AUTOMATIC = 0, ///< the ray cast up to RayCastVertexLimit() vertices, else the ID buffer
    VISIBILITY_ID_BUFFER = 1, ///< rendered: a vertex's triangle at its pixel or one of the 8 around it
    VISIBILITY_RAY_CAST = 2   ///< exact: no triangle meets the segment from the eye to the vertex
  };

  ///@{
  /// Which f(v) the view score sums (default VIEW_FUNCTION_LEVEL).
  vtkSetClampMacro(ViewFunction, int, VIEW_FUNCTION_LEVEL, VIEW_FUNCTION_ARRAY);
  vtkGetMacro(ViewFunction, int);
  ///@}

  ///@{
  /// h, the 1-based level of LPS used by VIEW_FUNCTION_LEVEL (default 1).
  vtkSetMacro(Level, int);
  vtkGetMacro(Level, int);
  ///@}

  ///@{
  /// The 0-based component of the chosen array used by VIEW_FUNCTION_ARRAY (default 0).
  vtkSetMacro(ArrayComponent, int);
  vtkGetMacro(ArrayComponent, int);
  ///@}

  ///@{
  /// The evenly spread starting views, 1..100000 (default 42).
  static constexpr int DefaultNumberOfCandidateViews = 42;
  vtkSetMacro(NumberOfCandidateViews, int);
  vtkGetMacro(NumberOfCandidateViews, int);
  ///@}

  ///@{
  /// Extra starting views guessed from the data, 0..20 (default 5): the directions of the 2562 dense ones from which
  /// the 256 largest f are most visible by an exact ray cast (no rendering), at least 10° apart. They catch needles
  /// of U a few degrees wide that no climb from the spread views finds (the bundled teapot: 0.947 of the exhaustive
  /// maximum without them, 1.000 with them). Under the ray cast rule, a mesh of at most 512 vertices uses all its
  /// vertices: the seeds then start from the best of the 2562 exact scores, at most twice the usual seed cost.
  /// Unused when Exhaustive.
  vtkSetMacro(NumberOfSeedViews, int);
  vtkGetMacro(NumberOfSeedViews, int);
  ///@}

  ///@{
  /// Score 2562 evenly spread views and no refinement (default off): the reference the search is measured against.
  vtkSetMacro(Exhaustive, bool);
  vtkGetMacro(Exhaustive, bool);
  vtkBooleanMacro(Exhaustive, bool);
  ///@}

  ///@{
  /// The side of the square offscreen image, in pixels, 16..4096 (default 512).
  static constexpr int DefaultImageSize = 512;
  vtkSetMacro(ImageSize, int);
  vtkGetMacro(ImageSize, int);
  ///@}

  ///@{
  /// θ, the camera's view angle in degrees, in (0, 180) (default 30, VTK's default).
  static constexpr double DefaultViewAngle = 30.0;
  vtkSetMacro(ViewAngle, double);
  vtkGetMacro(ViewAngle, double);
  ///@}

  ///@{
  /// The refinement stops when its step (an angle on the sphere of views) is under this many degrees, > 0
  /// (default 0.5).
  static constexpr double DefaultSearchTolerance = 0.5;
  vtkSetMacro(SearchTolerance, double);
  vtkGetMacro(SearchTolerance, double);
  ///@}

  ///@{
  /// The direction that is up in the picture under UP_REFERENCE, and the one the principal axis leans to under
  /// UP_PRINCIPAL_AXIS (default (0, 1, 0)).
  vtkSetVector3Macro(ReferenceUp, double);
  vtkGetVector3Macro(ReferenceUp, double);
  ///@}

  enum UpModes
  {
    UP_AUTOMATIC = 0,     ///< up from the mesh (lps::automaticUp: +Z when the Y extent is the smallest, else +Y)
    UP_REFERENCE = 1,     ///< ReferenceUp
    UP_PRINCIPAL_AXIS = 2 ///< the principal axis of the vertices most aligned with ReferenceUp, not levelled
  };

  ///@{
  /// How the camera's up is chosen (default UP_AUTOMATIC). Under UP_AUTOMATIC and UP_REFERENCE the camera is
  /// rolled so that the up direction points up in the picture (a level horizon); the field data array
  /// BestViewReferenceUp holds the direction used. Out-of-range values are clamped.
  vtkSetClampMacro(UpMode, int, UP_AUTOMATIC, UP_PRINCIPAL_AXIS);
  vtkGetMacro(UpMode, int);
  ///@}

  ///@{
  /// Only views from above: viewpoints on the up side of the mesh's centre (d · up >= 0, up as UpMode chooses);
  /// default on. Off: the whole sphere (the paper's search). On 14 meshes the best view from above had 2.9% less U
  /// on average (0 to 6.1%) than the best of the whole sphere (Documentation/bestview.md).
  vtkSetMacro(ViewsFromAbove, bool);
  vtkGetMacro(ViewsFromAbove, bool);
  vtkBooleanMacro(ViewsFromAbove, bool);
  ///@}

  ///@{
  /// Which vertices count as visible from a view (the class comment; default VISIBILITY_AUTOMATIC). Out-of-range
  /// values are clamped.
  vtkSetClampMacro(Visibility, int, VISIBILITY_AUTOMATIC, VISIBILITY_RAY_CAST);
  vtkGetMacro(Visibility, int);
  ///@}

  /// The largest mesh, in vertices (of the whole mesh when distributed), that VISIBILITY_AUTOMATIC ray-casts.
  static vtkIdType RayCastVertexLimit();

  /// The rule that `visibility` (a VisibilityType) means for a mesh of `vertices` vertices: VISIBILITY_ID_BUFFER or
  /// VISIBILITY_RAY_CAST.
  static int ResolveVisibility(int visibility, vtkIdType vertices);

  ///@{
  /// The processes a partitioned mesh is spread over; default: the global controller (pvbatch's MPI controller).
  virtual void SetController(vtkMultiProcessController*);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

  ///@{
  /// Figures of the last run: the views scored, the wall time of the search, in seconds (rendering or ray casting
  /// included), and the visibility rule used (VISIBILITY_ID_BUFFER or VISIBILITY_RAY_CAST; 0 before a run).
  vtkGetMacro(ViewsEvaluated, int);
  vtkGetMacro(SearchSeconds, double);
  vtkGetMacro(VisibilityUsed, int);
  ///@}

protected:
  vtkBestViewSelector();
  ~vtkBestViewSelector() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// ImageSize, ViewAngle, the numbers of candidate and seed views, SearchTolerance in range; false after reporting.
  bool CheckParameters();

  /// The search on a mesh spread over the processes of Controller (collective).
  int RequestDistributed(
    vtkPolyData* input, vtkInformationVector** inputVector, vtkPolyData* output, vtkPolyData* viewsOut);

  /// f(v) at every point (ReadPointFunction, then the rank sum for RankSum), all finite; false after reporting.
  bool ComputePointFunction(vtkPolyData* input, vtkInformationVector** inputVector, std::vector<double>& f);

  /// f(v) at surface's owned vertices, all finite; false on every process when one process failed (collective).
  bool ComputeOwnedPointFunction(vtkPolyData* input, vtkInformationVector** inputVector,
    const lps::DistributedSurface& surface, std::vector<double>& f);

  /// f at every point of input (Level, Array), or, for RankSum, f left empty and the LPS rows in signature
  /// (levels columns; `copy` holds them when LPS is not contiguous doubles). Reports and returns false on bad input.
  bool ReadPointFunction(vtkPolyData* input, vtkInformationVector** inputVector, std::vector<double>& f,
    std::vector<double>& copy, const double*& signature, int& levels);

  int ViewFunction = VIEW_FUNCTION_LEVEL;
  int Level = 1;
  int ArrayComponent = 0;
  int NumberOfCandidateViews = DefaultNumberOfCandidateViews;
  int NumberOfSeedViews = 5;
  bool Exhaustive = false;
  int ImageSize = DefaultImageSize;
  double ViewAngle = DefaultViewAngle;
  double SearchTolerance = DefaultSearchTolerance;
  double ReferenceUp[3] = { 0.0, 1.0, 0.0 };
  int UpMode = UP_AUTOMATIC;
  bool ViewsFromAbove = true;
  int Visibility = VISIBILITY_AUTOMATIC;
  int ViewsEvaluated = 0;
  int VisibilityUsed = 0;
  double SearchSeconds = 0.0;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkBestViewSelector(const vtkBestViewSelector&) = delete;
  void operator=(const vtkBestViewSelector&) = delete;
};

#endif
