// The project's one categorical palette: Tableau's 10 colours followed by their lighter variants. Segment pictures
// of the CLI, the ParaView plugin's SegmentId colour map and the curve plots all take their colours from here, so a
// segment (or a point's curve) has the same colour everywhere.
#pragma once

namespace lps
{

constexpr int CategoricalColorCount = 20;

/// RGB in 0..1; colour i of a category is CategoricalColors[i % CategoricalColorCount].
constexpr double CategoricalColors[CategoricalColorCount][3] = { { 0.122, 0.467, 0.706 }, { 1.000, 0.498, 0.055 },
  { 0.173, 0.627, 0.173 }, { 0.839, 0.153, 0.157 }, { 0.580, 0.404, 0.741 }, { 0.549, 0.337, 0.294 },
  { 0.890, 0.467, 0.761 }, { 0.498, 0.498, 0.498 }, { 0.737, 0.741, 0.133 }, { 0.090, 0.745, 0.812 },
  { 0.682, 0.780, 0.910 }, { 1.000, 0.733, 0.471 }, { 0.596, 0.875, 0.541 }, { 1.000, 0.596, 0.588 },
  { 0.773, 0.690, 0.835 }, { 0.769, 0.612, 0.580 }, { 0.969, 0.714, 0.824 }, { 0.780, 0.780, 0.780 },
  { 0.859, 0.859, 0.553 }, { 0.620, 0.855, 0.898 } };

/// The colour of category i (i >= 0).
constexpr const double* categoricalColor(int i)
{
  return CategoricalColors[i % CategoricalColorCount];
}

} // namespace lps
