// A distributed mesh gathered whole onto process 0, for the modes whose solvers span the whole mesh (the robust
// signature's factorisations and multigrid, the robust context's coarse space): the piece of every process goes to
// process 0, which computes, and each process gets its own vertices' rows back. The result is the serial run's on
// the same mesh, its vertices numbered by ascending global id (the robust values do not depend on that order beyond
// rounding). Process 0 then holds the whole mesh and its arrays: the cost of running it on one process.
#pragma once

#include "lpsDistributedSurface.h"

#include <vector>

namespace lps
{
namespace adapters
{

class GatheredSurface
{
public:
  /// Collective: after surface.build, gathers the owned vertices (positions, ids) and the triangles, each once (from
  /// the owner of its lowest-id corner), onto process 0.
  explicit GatheredSurface(const DistributedSurface& surface);

  bool isRoot() const { return this->Surface.group().rank() == 0; }
  /// On process 0: the whole mesh, vertex i the i-th smallest global id. Empty elsewhere.
  const Points& positions() const { return this->Positions; }
  const Triangles& triangles() const { return this->Corners; }

  /// Collective: each process's owned rows (ownedCount × components, in its owned order) onto process 0, which
  /// gets them as the whole mesh's rows (vertexCount × components); the other processes get an empty vector.
  std::vector<double> gatherRows(const std::vector<double>& ownedRows, int components) const;

  /// Collective: process 0's whole-mesh rows (ignored elsewhere) back to every process, as its owned rows.
  std::vector<double> scatterRows(const std::vector<double>& wholeRows, int components) const;

  /// Collective: process 0's values on every process.
  std::vector<double> fromRoot(const std::vector<double>& values) const;

private:
  const DistributedSurface& Surface;
  Points Positions;
  Triangles Corners;
  std::vector<std::vector<std::int64_t>> RowsOf; // on process 0: process r's owned vertices' rows, in its order
};

} // namespace adapters
} // namespace lps
