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
  /// A given camera (lps bestview) instead of ResetCamera + zoom 1.2, when useCamera is set.
  bool useCamera = false;
  double cameraPosition[3] = { 0.0, 0.0, 1.0 };
  double cameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double cameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double cameraViewAngle = 30.0;
};

/// Renders mesh offscreen coloured by the array and writes a PNG; false (message on stderr) on failure.
bool renderColorMap(vtkPolyData* mesh, const RenderOptions& options, const std::string& pngPath);

/// Renders mesh offscreen with one distinct colour per value of the integer cell array (e.g. SegmentId) and
/// writes a PNG; false (message on stderr) on failure.
bool renderCellCategories(vtkPolyData* mesh, const std::string& cellArrayName, int width, int height,
  const std::string& pngPath);

} // namespace cli
} // namespace lps
