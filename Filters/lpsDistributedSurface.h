// A triangle mesh distributed over the processes of a vtkMultiProcessController (pvbatch / pvserver under mpiexec),
// as the distributed filters see it: each process owns some vertices and holds, after them, the halo its
// operators reach. Everything here is collective: every process calls the same methods in the same order.
//
//  - Identity: the input's GlobalIds point attribute, or ids generated from the exact coordinates (points that
//    D3 duplicated on several processes are bit-identical copies) when it has none.
//  - Ownership: a vertex belongs to the lowest-ranked process that holds it (a directory spread over the processes
//    by id, so no process ever sees the whole mesh).
//  - Triangles: every triangle with a corner at an owned vertex, once (duplicates, e.g. ghost cells, merged by
//    their corner ids).
//  - Halo: the other corners of those triangles; addSpatialHalo adds every vertex within a radius of an owned
//    vertex (G's 3σ ball), growRings the triangles nr − 1 rings further out (the context's rings).
#pragma once

#include "Types.h"
#include "lpsVTKMeshConversion.h"

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkMultiProcessController;
class vtkPolyData;

namespace lps
{
namespace adapters
{

/// The collective operations the distributed filters need, over any vtkMultiProcessController.
class ProcessGroup
{
public:
  explicit ProcessGroup(vtkMultiProcessController* controller);

  int rank() const { return this->Rank; }
  int size() const { return this->Size; }

  /// True on every process when value is true on every process.
  bool all(bool value) const;
  /// all(ok), and where this process was ok but another was not, an error on filter: "Another process <failed>
  /// (see its message); process R stops too." (the process that failed has reported why). Collective.
  bool allOrReport(vtkAlgorithm* filter, bool ok, const char* failed) const;
  double sum(double value) const;
  std::int64_t sum(std::int64_t value) const;
  /// values[r] of process r, on every process.
  std::vector<double> allGather(const std::vector<double>& mine) const;

  /// outgoing[r] goes to process r; returns incoming[r] from process r (a pairwise schedule: in round s, process
  /// p trades with (s − p) mod size, the lower rank sending first, so blocking sends never deadlock).
  std::vector<std::vector<double>> allToAll(const std::vector<std::vector<double>>& outgoing) const;
  std::vector<std::vector<std::int64_t>> allToAll(const std::vector<std::vector<std::int64_t>>& outgoing) const;

private:
  template<typename T>
  std::vector<std::vector<T>> trade(const std::vector<std::vector<T>>& outgoing) const;

  vtkMultiProcessController* Controller;
  int Rank = 0, Size = 1;
};

/// How a filter runs under controller: on its own (one process, or one process holding all the cells; the others
/// hold none and pass their empty input on), or distributed. Collective when there are several processes.
enum class Distribution
{
  Serial,
  Idle,       ///< another process holds the whole mesh: pass the empty input through, silently
  Distributed ///< several processes hold cells
};
Distribution distributionOf(vtkMultiProcessController* controller, vtkPolyData* input);

/// How a surface filter that can run distributed goes on after its parameter checks (collective): Finished when
/// this process is Idle (its empty input passed on, finishedWith 1) or its serial input is empty or unreadable
/// (readSurface's warning or error, finishedWith 1 or 0); Serial with mesh read; Distributed with the piece left to
/// DistributedSurface::build, which reads it on every process together.
enum class SurfaceStart
{
  Finished,
  Serial,
  Distributed
};
SurfaceStart startSurface(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const char* result, TriangleMeshView& mesh, int& finishedWith);

/// For the filters that run on one process only, under the global controller: Proceed (serial), PassThrough
/// (another process holds the whole mesh: the caller passes its empty input on), or Refused (the mesh is spread
/// over several processes; reported through filter's error event with `why` and what to do). Collective.
enum class SerialOnly
{
  Proceed,
  PassThrough,
  Refused
};
SerialOnly serialOnly(vtkAlgorithm* filter, vtkPolyData* input, const char* what, const char* why);

/// Hash of three 64-bit words (vertex ids of a triangle, or the bits of a point's coordinates).
struct IdTripleHash
{
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const
  {
    std::uint64_t h = 1469598103934665603ULL; // FNV-1a over the words
    for (const std::int64_t word : k)
    {
      h = (h ^ static_cast<std::uint64_t>(word)) * 1099511628211ULL;
    }
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

class DistributedSurface
{
public:
  /// Reads this process's piece and builds ownership and the owned vertices' triangles. Returns false on every
  /// process when the piece of any process cannot be used; the process at fault reports why through filter's
  /// error event, the others that another process failed.
  bool build(vtkAlgorithm* filter, vtkPolyData* piece, vtkMultiProcessController* controller);

  /// Adds (with their input positions) every vertex of the mesh within radius of an owned vertex.
  void addSpatialHalo(double radius);

  /// Adds the triangles at every halo vertex fewer than `rounds` + 1 hops from an owned vertex, and their corners.
  void growRings(int rounds);

  /// Fixes the halo and the exchange plan: call after the last addSpatialHalo/growRings, before exchange.
  void finishHalo();

  /// Overwrites the halo rows [ownedCount, vertexCount) of an n×components array with the owners' rows.
  void exchange(double* rows, int components) const;

  /// Completes a per-point array of the piece given to build, whose rows ownedPieceRows() hold this process's
  /// values: every other row (a vertex owned elsewhere, or a second copy of an owned one) gets its owner's.
  void completePiece(double* pieceRows, int components) const;

  /// The piece's row of each owned vertex (its first point there): the filters write their results straight into
  /// the output array, which is 3DLPS- or Context-sized fresh memory, then call completePiece.
  const std::vector<std::int64_t>& ownedPieceRows() const { return this->OwnedPieceRow; }

  std::size_t ownedCount() const { return this->Owned; }
  std::size_t vertexCount() const { return this->Ids.size(); }
  const std::vector<std::int64_t>& globalIds() const { return this->Ids; }
  Points positions() const;
  Triangles triangles() const;
  /// The local vertex of each point of the piece given to build.
  const std::vector<std::int32_t>& pieceVertices() const { return this->PieceVertex; }
  const ProcessGroup& group() const { return *this->Group; }

private:
  std::int32_t addVertex(std::int64_t id, int owner, const double* xyz);
  /// Sends trianglesFor[r] (local corners) to process r, and merges what arrives.
  void shareTriangles(const std::vector<std::vector<std::array<std::int32_t, 3>>>& trianglesFor);
  void addTriangle(const std::array<std::int32_t, 3>& corners);
  /// Writes the halo rows, (vertexCount − ownedCount) × components, from the owners' rows; an owner reads owned
  /// vertex v at row rowOf[v] of rows (rowOf nullptr: row v).
  void fetchHalo(const double* rows, const std::int64_t* rowOf, int components, double* haloRows) const;

  std::unique_ptr<ProcessGroup> Group;
  std::vector<std::int64_t> Ids;   // local vertex → global id (owned first)
  std::vector<int> Owner;          // local vertex → owning process
  std::vector<double> Coordinates; // local vertex → input position
  std::unordered_map<std::int64_t, std::int32_t> LocalOf;
  std::size_t Owned = 0;
  std::vector<std::array<std::int32_t, 3>> Corners;                                       // local triangles
  std::unordered_map<std::array<std::int64_t, 3>, std::int32_t, IdTripleHash> TriangleOf; // rotated corner ids
  std::vector<std::vector<std::int32_t>> TrianglesAt; // owned vertex → its triangles, for growRings
  std::vector<bool> Expanded;                         // local vertex → its triangles are all here
  std::vector<std::int32_t> PieceVertex;
  std::vector<std::int64_t> OwnedPieceRow;
  std::vector<std::vector<std::int32_t>> SendRows; // process → owned rows it asked for
  std::vector<std::vector<std::int32_t>> HaloRows; // process → halo rows it sends, in that order
};

} // namespace adapters
} // namespace lps
