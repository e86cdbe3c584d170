// What a 3DLPS run of the paper's pyramid will cost, estimated before it starts: the Gaussian G reaches a 3σ ball
// around each vertex, so a σ far above the mean edge (or many levels, or G rebuilt at every level) can ask for more
// memory than the machine has or for hours. The signature filter warns with these estimates before it builds G, so
// ParaView, Python and the command line see the same warning.
#pragma once

#include "LaplacianPyramidSignature.h"
#include "Types.h"

#include <string>
#include <vector>

namespace lps
{

struct SignatureCostEstimate
{
  bool valid = false;        ///< false for a mesh without area or edges (the filter reports those itself)
  double sigma = 0.0;        ///< the σ the run will use (resolvedSigma)
  double ballVertices = 0.0; ///< vertices in a 3σ ball, on a locally flat surface: 1 + π(3σ)² / (area per vertex)
  double gaussianBytes = 0.0;
  double seconds = 0.0; ///< the levels' wall time, on this project's 2-core machine
};

/// The estimate for a run of options on the mesh. Linear in the triangles; the mean edge is taken over the
/// triangles' sides (an inner edge counted twice: close enough for an estimate, and no topology to build).
SignatureCostEstimate estimateSignatureCost(
  const Points& positions, const Triangles& triangles, const SignatureOptions& options);

/// The warnings an estimate calls for on a machine with memoryBytes of memory (0: unknown, no memory warning):
/// G over half of it, or a run over a minute (or over 1000 levels). Empty when none applies.
std::vector<std::string> signatureCostWarnings(
  const SignatureCostEstimate& estimate, std::size_t vertices, const SignatureOptions& options, double memoryBytes);

/// This machine's physical memory in bytes (0 where it cannot be read).
double physicalMemoryBytes();

} // namespace lps
