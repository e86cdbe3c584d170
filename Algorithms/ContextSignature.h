// Context 3DLPS: a per-vertex signature averaged over the edge-hop rings around each vertex.
//
//   ring_i(v) = the vertices exactly i edge hops from v (ring_0 = {v}), i = 0..nr
//   S̄_i(v)    = mean of the signature over ring_i(v); an empty ring (a small component) repeats the last
//               non-empty mean
//   context   = (S̄_0, ..., S̄_nr): m·(nr+1) values per vertex, ring-major (value i·m + k is ring i, level k+1)
#pragma once

#include "MeshTopology.h"

namespace lps
{

/// Computes the context signature. Sources are processed 64 at a time by one bit-parallel breadth-first search;
/// positions (optional) only group them into compact patches, which makes that search cheaper.
/// Inputs:  rings        1-rings of the mesh (buildOneRings)
///          positions    n×3 vertex positions, or nullptr
///          signature    n×m row-major per-vertex signature (3DLPS, HKS, WKS, ...)
///          m, nr        m ≥ 1, nr ≥ 0
///          sourceCount  the rows to compute: vertices [0, sourceCount) (a process's owned vertices, whose nr-ring
///                       balls the piece holds with their 1-rings; SIZE_MAX: all)
///          rowOf        the output row of each source vertex (nullptr: the vertex itself), so that a caller can
///                       write straight into an array ordered otherwise
/// Output:  context      m(nr+1) values per row, row-major (caller-allocated: min(n, sourceCount) rows, or as
///                       many as rowOf reaches)
/// Throws std::invalid_argument for m < 1 or nr < 0.
void contextSignature(const SparseRows& rings, const Points* positions, const double* signature, int m,
  int numberOfRings, double* context, const ParallelFor& parallelFor = serialFor, const ProgressCallback& progress = {},
  std::size_t sourceCount = SIZE_MAX, const std::int64_t* rowOf = nullptr);

} // namespace lps
