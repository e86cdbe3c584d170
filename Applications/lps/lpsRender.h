// Offscreen pictures of a point array's colour map, for the demo and the image-regression test.
#pragma once

#include <string>

class vtkPolyData;
class vtkRenderWindow;

namespace lps
{
namespace cli
{

struct RenderOptions
{
  std::string arrayName = "LPS";
  int component = 0; ///< 0-based component of the array
  int width = 800;
  int height = 600;
  /// The colour range: from the clipPercent-th to the (100 − clipPercent)-th percentile of the values, so that
  /// a few outliers do not wash out the map; 0 = the full range. The bar's title says when values were clipped.
  double clipPercent = 2.0;
  std::string title; ///< scalar bar title; default "<array> <component>"
  /// Without a given camera, the view fitted to the mesh looks along −viewDirection with viewUp up (default
  /// along −Z, +Y up).
  double viewDirection[3] = { 0.0, 0.0, 1.0 };
  double viewUp[3] = { 0.0, 1.0, 0.0 };
  /// A given camera (lps bestview) instead of the fitted view, when useCamera is set.
  bool useCamera = false;
  double cameraPosition[3] = { 0.0, 0.0, 1.0 };
  double cameraFocalPoint[3] = { 0.0, 0.0, 0.0 };
  double cameraViewUp[3] = { 0.0, 1.0, 0.0 };
  double cameraViewAngle = 30.0;
};

/// Throws UsageError (exit 2, before any work) when no X display can be opened: rendering goes through GLX, which
/// needs an X server even offscreen. `what` names what renders ("--png", "the bestview step").
void requireDisplay(const std::string& what);

/// Renders the (offscreen) window and writes its picture to a PNG; false (message on stderr) on failure.
bool writeWindowPNG(vtkRenderWindow* window, const std::string& pngPath);

/// Renders mesh offscreen coloured by the array and writes a PNG; false (message on stderr) on failure.
bool renderColorMap(vtkPolyData* mesh, const RenderOptions& options, const std::string& pngPath);

/// Renders mesh offscreen with one distinct colour per value of the integer cell array (e.g. SegmentId) and
/// writes a PNG; false (message on stderr) on failure.
bool renderCellCategories(
  vtkPolyData* mesh, const std::string& cellArrayName, int width, int height, const std::string& pngPath);

} // namespace cli
} // namespace lps
