// Best-view selection (the paper's second application): viewpoints on a sphere around the mesh, the fixed
// camera model, the upright, the per-vertex function f(v) and the search for the view of largest
//
//   U(P) = Σ_{v ∈ F(P)} f(v)          F(P): the vertices visible from viewpoint P
//
// with f(v) = a level of the 3DLPS, the rank sum of the paper's Eq. 9, or any point scalar. Visibility itself is
// not computed here (the VTK filter renders it; RayVisibility.h is the exact reference): the search only sees a
// score callback of the view direction.
#pragma once

#include "Types.h"

#include <Eigen/Core>

#include <functional>
#include <vector>

namespace lps
{

/// The icosahedron subdivided `levels` times (each triangle split in 4 at its edge midpoints, new vertices pushed
/// onto the unit sphere): 10·4^levels + 2 unit vertices and 20·4^levels triangles, outward-oriented.
/// Throws std::invalid_argument for levels outside 0..7.
void subdividedIcosahedron(int levels, Points& positions, Triangles& triangles);

/// Unit directions of the icosahedron subdivided `levels` times (1→4 midpoint split, projected on the sphere):
/// 10·4^levels + 2 directions (12, 42, 162, 642, 2562 for levels 0..4), nearly evenly spread.
std::vector<Eigen::Vector3d> icosahedronDirections(int levels);

/// `count` unit directions on the Fibonacci (golden-angle) spiral, for counts that are no icosahedron size.
std::vector<Eigen::Vector3d> fibonacciDirections(int count);

/// The subdivided icosahedron when `count` is one of its sizes (12, 42, 162, ...), else the Fibonacci set.
/// Throws std::invalid_argument for count < 1.
std::vector<Eigen::Vector3d> evenDirections(int count);

/// The fixed camera model, so that answers compare (it is what vtkRenderer::ResetCamera does):
/// centre c and radius r are the centre and half-diagonal of the bounding box; for a unit direction d the camera
/// sits at c + D·d with D = r / sin(θ/2) and looks at c (perspective, view angle θ, square image), so the bounding
/// sphere just fits the view cone.
struct CameraModel
{
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
  double viewAngleDegrees = 30.0;
  /// The mesh's principal axes (unit columns, any order) and the reference up used to pick the upright.
  Eigen::Matrix3d principalAxes = Eigen::Matrix3d::Identity();
  Eigen::Vector3d referenceUp = Eigen::Vector3d::UnitY();
  /// Roll the camera so that referenceUp points up in the picture (a level horizon); off: the principal axis
  /// most aligned with referenceUp is the picture's up.
  bool rollToReferenceUp = true;

  double distance() const;
  Eigen::Vector3d position(const Eigen::Vector3d& direction) const;

  /// The view up for direction d, orthogonal to d, unit length. Rolled (rollToReferenceUp): referenceUp made
  /// orthogonal to d. Otherwise, and when d is within 15° of referenceUp (looking along it): the principal axis
  /// most aligned with referenceUp (signed towards it) that is not within 15° of d, made orthogonal to d.
  Eigen::Vector3d up(const Eigen::Vector3d& direction) const;
};

/// The camera model of a mesh: bounding box centre and half-diagonal, principal axes of the vertex covariance.
/// Throws std::invalid_argument for an empty point set or a view angle outside (0, 180).
CameraModel cameraModelOf(
  const Points& positions, double viewAngleDegrees, const Eigen::Vector3d& referenceUp = Eigen::Vector3d::UnitY());

/// What a mesh stands on, for automaticUp: for the Y and the Z axis, the rectangle (in the two other coordinates)
/// spanned by the vertices in the bottom slab, within 3% of the axis's extent above the mesh's minimum.
struct BottomSupport
{
  /// [axis 0: Y, 1: Z] the rectangle's min and max of the two other coordinates (lo0, hi0, lo1, hi1); empty
  /// (lo > hi) without vertices.
  double rectangle[2][4] = { { 1e300, -1e300, 1e300, -1e300 }, { 1e300, -1e300, 1e300, -1e300 } };
};

/// The bottom support of some vertices, the slabs taken from the whole mesh's box [lo, hi] (so that the supports of
/// a mesh's pieces combine into the whole mesh's).
BottomSupport bottomSupport(const Points& positions, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// The union of two supports (of two pieces of one mesh).
BottomSupport combined(const BottomSupport& a, const BottomSupport& b);

/// The up direction a mesh most likely has: +Z when the mesh stands on a wider base along Z than along Y (the
/// bottom rectangle's share of the mesh's cross-section at least 1.5 times larger: Z-up scans and CAD, a Z-up
/// standing figure on its feet), else +Y, the convention of VTK, OBJ, PLY and OFF files from graphics. An
/// upside-down mesh stays upside-down. lo, hi: the mesh's box.
Eigen::Vector3d automaticUp(const BottomSupport& support, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

/// automaticUp of all the vertices of a mesh (at least one).
Eigen::Vector3d automaticUp(const Points& positions);

/// f(v) = Σ_i rank(v, i) (the paper's Eq. 9): rank(v, i) is v's 0-based position when all vertices are sorted by
/// column i ascending; tied vertices share the mean of their ranks.
/// Inputs: values n×m row-major (e.g. the 3DLPS), m ≥ 1.  Output: n rank sums.
std::vector<double> rankSum(const double* values, std::size_t n, int m);

/// The score of a view direction (unit vector from the centre to the camera): U of that view.
using ViewScore = std::function<double(const Eigen::Vector3d& direction)>;

struct ViewSearchOptions
{
  int candidates = 42;           ///< evenly spread starting views (evenDirections)
  bool exhaustive = false;       ///< only score exhaustiveViews evenly spread views, no refinement
  int exhaustiveViews = 2562;    ///< the dense reference set (subdivided icosahedron, 4 subdivisions)
  int refineFrom = 3;            ///< local refinement starts from this many best candidates
  double toleranceDegrees = 0.5; ///< refinement stops when its step falls under this angle
  /// Extra starting views (e.g. guessed from the data), scored after the candidates and, like them, eligible as
  /// refinement starts; unused when exhaustive.
  std::vector<Eigen::Vector3d> seeds;
  /// When non-zero, only views from above are scored: directions d with d·above ≥ 0 (the others are skipped,
  /// never scored or listed).
  Eigen::Vector3d above = Eigen::Vector3d::Zero();
};

struct EvaluatedView
{
  Eigen::Vector3d direction;
  double score = 0.0;
  bool candidate = false; ///< one of the evenly spread starting views (else visited by refinement)
};

struct ViewSearchResult
{
  Eigen::Vector3d bestDirection = Eigen::Vector3d::UnitZ();
  double bestScore = 0.0;
  std::vector<EvaluatedView> views; ///< every view scored, in order
};

/// Maximises score over the sphere. Candidates first; then from each of the refineFrom best a gradient-free
/// pattern search (a compass search on the sphere, after Lee et al. 2005's descent heuristic): try the four moves
/// of the current step along two orthogonal tangent directions, go to the best improving one, else halve the
/// step; stop when the step is under toleranceDegrees. The first step is half the candidates' mean spacing.
/// Ties keep the earlier view. Throws std::invalid_argument for bad options, lps::Cancelled when progress
/// returns false.
ViewSearchResult searchBestView(
  const ViewScore& score, const ViewSearchOptions& options, const ProgressCallback& progress = {});

} // namespace lps
