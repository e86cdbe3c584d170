// The union of axis-aligned boxes gathered from several processes (the whole mesh's box in a distributed run).
#pragma once

#include <array>
#include <vector>

namespace lps
{

/// The smallest box holding every non-empty box of `boxes`.
/// Inputs:  boxes  consecutive 6-tuples in VTK's bounds order (x lo, x hi, y lo, y hi, z lo, z hi); a box whose
///                 x lo > x hi is empty (what VTK reports for a process that draws nothing) and is skipped
/// Output:  the union, in the same order; (+∞, −∞, +∞, −∞, +∞, −∞) when every box is empty or there is none.
/// Throws std::invalid_argument when the size is not a multiple of 6.
std::array<double, 6> boxUnion(const std::vector<double>& boxes);

} // namespace lps
