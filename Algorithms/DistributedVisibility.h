// Best-view selection on a mesh spread over processes (over DistributedSurface.h): the global reductions that
// make every process see the numbers the serial run computes on the whole mesh, so that all of them run the view
// search in lock step. Everything here is collective: every process calls the same functions in the same order.
//
//  - The camera model from reduced extents and moments (cameraModelOf's box and covariance of the whole mesh).
//  - The rank sum (Eq. 9) over all vertices, for the owned ones.
//  - The heaviest vertices of the whole mesh, with their positions, for the seed views' ray cast.
//  - Sort-last compositing of the ID buffers: a pixel shows a process's triangle where that process's depth is the
//    smallest of all processes' depths at the pixel.
//  - Coincident vertices owned by different processes count as one, as in the serial rule.
//  - The exact ray cast (VISIBILITY_RAY_CAST): every process casts every vertex's ray against its own triangles,
//    and a ray is blocked when it is blocked on some process.
//
// Why the views are the serial run's: a triangle is rasterised from the same float corners (VTK's shift and scale
// of them fitted to the whole mesh's box, see IdBufferRenderer), in the same corner order (DistributedSurface keeps
// the piece's, and D3 and vtkDataSetSurfaceFilter keep the input's: measured on the bundled meshes), with the same
// matrices (near and far fitted to the whole mesh's box), so it covers the same pixels at the same depths as in the
// serial ID buffer, and GL's fill rule gives a pixel on an edge shared by two triangles to one of them. So where
// one triangle is nearest at a pixel, the processes holding it keep the pixel and no other does: the serial ID
// buffer. Where it can differ:
//  - Two different triangles at exactly the same 24-bit depth at one pixel, on two processes (overlapping or
//    touching surfaces): the serial buffer shows the one drawn last, here both count, so a vertex can be seen that
//    the serial run does not see.
//  - A partitioner that rotates a triangle's corners: GL's depth interpolation depends on the corner order in its
//    last bit, which flips the nearest of two triangles that close (measured: rotating every triangle to start at
//    its smallest id changed the score of 1 of the wolf's 151 rank-sum views, by 2e-4).
//  - The up vector comes from the covariance summed in another order: equal to within 2e-15 here, but the principal
//    axes of a nearly isotropic mesh are ill-conditioned.
//  - Generated ids (no GlobalIds) merge coincident vertices into one, so a mesh with coincident vertices (the
//    bundled teapot) is not the serial mesh: f, U and the covariance count such a point once.
// The ray cast has none of the ID buffer's cases: a ray's verdict is a yes/no over triangles, each tested from the
// same doubles as in the serial run (the corners in the piece's order, the eye from the same camera model), so the
// visible vertices are the serial run's (with GlobalIds) and only the summation order of U differs.
#pragma once

#include "DistributedSurface.h"
#include "RayVisibility.h"
#include "SeedViews.h"
#include "ViewSphere.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace lps
{

/// The box of the whole mesh's vertices (lo x, y, z, hi x, y, z), from the owned vertices of every process.
std::array<double, 6> wholeMeshBox(const DistributedSurface& surface);

/// cameraModelOf of the whole mesh, from the owned vertices of every process: the box is exact (min/max of the
/// same numbers), the covariance Σ (x − mean)(x − mean)ᵀ is summed per process around the global mean, then over
/// the processes in rank order, so it equals the serial one up to summation order (its principal axes to about
/// 1e-15 unless two eigenvalues nearly coincide). The same model on every process.
CameraModel distributedCameraModel(
  const DistributedSurface& surface, double viewAngleDegrees, const Eigen::Vector3d& referenceUp);

/// automaticUp of the whole mesh: every process's bottom support against the whole mesh's box, combined.
Eigen::Vector3d distributedAutomaticUp(const DistributedSurface& surface);

/// U summed over the processes in rank order (the same total on every process), and whether any process asked to
/// stop, in one gather per view, so that all stop at the same view. Throws Cancelled on every process then.
double sumViewScore(const Communicator& group, double ownedScore, bool stopAsked);

/// rankSum (Eq. 9) over the vertices of all processes, for the owned ones: ownedValues is owned × m row-major.
/// Gathers one column (one double per vertex of the mesh) at a time, so that ranks and ties are those of the
/// serial sort; the sums come out bit for bit as the serial ones.
std::vector<double> distributedRankSum(const Communicator& group, const double* ownedValues, std::size_t owned, int m);

struct HeavyVertex
{
  double value = 0.0;   ///< f
  std::int64_t id = -1; ///< global id
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
};

/// heaviestVertices of the whole mesh: the `count` largest f (ties: the smaller global id first, as the serial run
/// prefers the smaller vertex index), in that order, on every process. ownedF: f of the owned vertices (local rows
/// [0, owned)).
std::vector<HeavyVertex> wholeMeshHeaviestVertices(
  const DistributedSurface& surface, const std::vector<double>& ownedF, std::size_t count);

/// heavyVertexSeeds on the whole mesh: the heavy vertices are the whole mesh's; each process casts every ray against
/// its own triangles (localRays holds those at its owned vertices, so every triangle is on some process) and a ray
/// is blocked when it is blocked on any process, which is the serial test on the union. Collective.
std::vector<Eigen::Vector3d> distributedHeavyVertexSeeds(const DistributedSurface& surface,
  const RayVisibility& localRays, const CameraModel& model, const std::vector<double>& ownedF, std::size_t heavyCount,
  std::size_t count, const ParallelFor& parallel = serialFor);

/// Sort-last compositing (an all-reduce MIN of the depth buffers): returns, per pixel, whether this process lost it
/// (its depth there is not the smallest of the processes' depths). A pixel whose smallest depth two processes share
/// (the same triangle held by both, or two triangles at one depth: see above) is kept by both.
std::vector<unsigned char> lostPixels(const Communicator& group, const std::vector<float>& depth);

/// The owned vertices at exactly the position of a vertex owned by another process (patch seams: the bundled
/// teapot's poles, with GlobalIds that keep the copies apart), and the exchange that lets them count as one, as
/// the serial rule does: a copy is seen when any copy is. Each process judges its own copies (their triangles are
/// all there); a directory spread over the processes by position ORs the verdicts of each position's copies.
class CoincidentCopies
{
public:
  /// Finds the positions shared across processes. Collective.
  void build(const DistributedSurface& surface);

  /// visible[v] for the owned vertices v with copies elsewhere becomes the OR over all their copies. Collective;
  /// nothing is sent when no position is shared across processes.
  void combine(std::vector<unsigned char>& visible) const;

private:
  const Communicator* Group = nullptr;
  bool Any = false;                                  ///< some position is shared, on some process
  std::vector<std::vector<std::int32_t>> Shared;     ///< directory process → the owned vertices sent there
  std::vector<std::vector<std::int32_t>> PositionOf; ///< as directory: source process → position of each entry
  std::size_t Positions = 0;                         ///< as directory: the shared positions it holds
};

/// RayVisibility's rule on the whole mesh, for the owned vertices: the position of every vertex of the mesh is
/// gathered on every process once (not the triangles); per view, each process casts all their rays against its own
/// triangles (those at its owned vertices, so each triangle of the mesh is on some process), skipping the
/// triangles at the ray's own vertex, and the verdicts are OR-ed over the processes (one byte per vertex).
class DistributedRayCast
{
public:
  /// localRays: the hierarchy over surface's triangles (positions() and triangles()); kept by reference. Collective.
  DistributedRayCast(const DistributedSurface& surface, const RayVisibility& localRays);

  /// visible[v] for the owned vertices v (local rows [0, owned)) seen from eye, by the serial rule. Collective.
  void visibleFrom(const Eigen::Vector3d& eye, std::vector<unsigned char>& visible, const ParallelFor& parallel) const;

private:
  const RayVisibility& Rays;
  const Communicator& Group;
  std::size_t Owned = 0;
  std::size_t FirstOwned = 0;              ///< this process's owned vertices among Targets
  std::vector<Eigen::Vector3d> Targets;    ///< every vertex of the mesh, process by process, in owned order
  std::vector<std::int32_t> SkippedCorner; ///< per target: its local vertex here (−1: not here)
};

} // namespace lps
