// A triangle mesh distributed over processes, as the distributed algorithms see it: each process owns some vertices
// and holds, after them, the halo its operators reach. Every method is collective: every process calls the same
// methods in the same order. The processes are reached only through the Communicator given to build.
//
//  - Identity: the pieces' global ids, or ids generated from the exact coordinates (points that a partitioner
//    duplicated on several processes are bit-identical copies) when they have none.
//  - Ownership: a vertex belongs to the lowest-ranked process that holds it (a directory spread over the processes
//    by id, so no process ever sees the whole mesh).
//  - Triangles: every triangle with a corner at an owned vertex, once (duplicates, e.g. ghost cells, merged by
//    their corner ids).
//  - Halo: the other corners of those triangles; addSpatialHalo adds every vertex within a radius of an owned
//    vertex (G's 3σ ball), growRings the triangles nr − 1 rings further out (the context's rings).
#pragma once

#include "Communicator.h"
#include "DistributedLaplacianPyramid.h"
#include "Types.h"

#include <array>
#include <memory>
#include <unordered_map>
#include <vector>

namespace lps
{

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

/// The key of a position: the bits of its coordinates, −0 read as +0 (they compare equal).
std::array<std::int64_t, 3> positionKey(const Eigen::RowVector3d& position);

/// The process that keeps the directory entry of a key (ids, positions) among `size` processes.
int directoryOf(const std::array<std::int64_t, 3>& key, int size);

class DistributedSurface
{
public:
  /// Builds ownership and the owned vertices' triangles from this process's piece.
  /// Inputs:  communicator  the processes (kept for the later calls)
  ///          positions     the piece's n points, finite
  ///          triangles     its triangles, corners in [0, n)
  ///          pieceIds      n global ids ≥ 0, or nullptr; the ids are generated from the coordinates unless every
  ///                        process gives them
  void build(std::shared_ptr<const Communicator> communicator, const Points& positions, const Triangles& triangles,
    const std::vector<std::int64_t>* pieceIds);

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

  /// A per-point array of the piece given to build (pieceRows, n × components) as local rows (rows, vertexCount ×
  /// components): the owned ones copied, the halo's from their owners (exchange).
  void toLocalRows(const double* pieceRows, int components, double* rows) const;

  /// The whole mesh's distinct-edge sums and area (ownedMeasures summed over the processes; collective).
  OwnedMeasures globalMeasures() const;

  /// The mean edge length of the whole mesh, each distinct edge counted once over all processes (collective).
  double meanEdgeLength() const;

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
  const Communicator& group() const { return *this->Group; }

private:
  std::int32_t addVertex(std::int64_t id, int owner, const double* xyz);
  /// Sends trianglesFor[r] (local corners) to process r, and merges what arrives.
  void shareTriangles(const std::vector<std::vector<std::array<std::int32_t, 3>>>& trianglesFor);
  void addTriangle(const std::array<std::int32_t, 3>& corners);
  /// Writes the halo rows, (vertexCount − ownedCount) × components, from the owners' rows; an owner reads owned
  /// vertex v at row rowOf[v] of rows (rowOf nullptr: row v).
  void fetchHalo(const double* rows, const std::int64_t* rowOf, int components, double* haloRows) const;

  std::shared_ptr<const Communicator> Group;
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

} // namespace lps
