// A distributed mesh gathered whole onto process 0, for the modes whose solvers span the whole mesh (the robust
// signature's factorisations and multigrid, the robust context's coarse space): the piece of every process goes to
// process 0, which computes, and each process gets its own vertices' rows back. The result is the serial run's on
// the same mesh, its vertices numbered by ascending global id (the robust values do not depend on that order beyond
// rounding, the context's coarse space aside). Process 0 then holds the whole mesh and its arrays: the cost of
// running it on one process.
#pragma once

#include "DistributedSurface.h"

#include <vector>

namespace lps
{

class GatheredSurface
{
public:
  /// Collective: takes a built surface (DistributedSurface::build, no halo added) and gathers the owned vertices
  /// (positions, ids) and the triangles, each once (from the owner of its lowest-id corner), onto process 0.
  void gather(DistributedSurface surface);

  bool isRoot() const { return this->Surface.group().rank() == 0; }
  const Communicator& group() const { return this->Surface.group(); }
  const DistributedSurface& surface() const { return this->Surface; }
  /// On process 0: the whole mesh, vertex i the i-th smallest global id. Empty elsewhere.
  const Points& positions() const { return this->Positions; }
  const Triangles& triangles() const { return this->Corners; }

  /// Collective: the rows of this process's own vertices, taken from a per-point array of its piece (pieceRows,
  /// n × components), onto process 0 as the whole mesh's rows (vertexCount × components); empty elsewhere.
  std::vector<double> gatherPiece(const double* pieceRows, int components) const;

  /// Collective: process 0's whole-mesh rows (ignored elsewhere) back into every process's piece array (n ×
  /// components): its own vertices' rows, and every other point of the piece its owner's.
  void scatterToPiece(const std::vector<double>& wholeRows, int components, double* pieceRows) const;

  /// Collective: process 0's values on every process.
  std::vector<double> fromRoot(const std::vector<double>& values) const;

private:
  DistributedSurface Surface;
  Points Positions;
  Triangles Corners;
  std::vector<std::vector<std::int64_t>> RowsOf; // on process 0: process r's owned vertices' rows, in its order
};

} // namespace lps
