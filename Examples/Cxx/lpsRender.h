// Offscreen pictures of a point array's colour map, for the demo and the image-regression test.
#pragma once

#include <string>

class vtkPolyData;

namespace lps
{
namespace cli
{

struct RenderOptions
{
  std::string arrayName = "LPS";
  int component = 0;       ///< 0-based component of the array
  int width = 800;
  int height = 600;
  double lowPercentile = 2.0;  ///< colour range: these percentiles of the values, so a few outliers do not
  double highPercentile = 98.0; ///< wash out the map
  std::string title;       ///< scalar bar title; default "<array> S<k>"
};

/// Renders mesh offscreen coloured by the array and writes a PNG; false (message on stderr) on failure.
bool renderColorMap(vtkPolyData* mesh, const RenderOptions& options, const std::string& pngPath);

} // namespace cli
} // namespace lps
