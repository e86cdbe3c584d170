// The rendered visibility rule's VTK side (vtkBestViewSelector's VISIBILITY_ID_BUFFER): an offscreen render window
// that draws the triangles with their index + 1 as a flat colour and reads the image back for the rule of
// Algorithms/IdBufferVisibility.h, for the serial run and for each process's part of a distributed one.
#pragma once

#include "Types.h"
#include "ViewSphere.h"
#include "lpsVTKMeshConversion.h"

#include <vtkSmartPointer.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class vtkRenderWindow;
class vtkRenderer;
class vtkUnsignedCharArray;

namespace lps
{
namespace adapters
{

/// 24-bit colours: ids 1 .. 2^24-1 (0 is the background).
constexpr std::int64_t MaximumTriangles = (std::int64_t{ 1 } << 24) - 2;

/// The ID buffer: the triangles drawn once into an offscreen window with their index + 1 as a flat colour; one
/// window and GL context for all the views of a run.
class IdBufferRenderer
{
public:
  /// wholeMeshBox (lo x, y, z, hi x, y, z): when this process draws only its part of a mesh, the whole mesh's box.
  /// Its two corners are added as points of no triangle, so that VTK's shift and scale of the float coordinates it
  /// draws (VBO AUTO_SHIFT_SCALE, computed from the range of the points) are the serial run's: otherwise each
  /// process rounds its corners differently, and the same triangle gets other depths on two processes.
  /// mesh is kept by reference: it must outlive the renderer.
  IdBufferRenderer(const TriangleMeshView& mesh, int size, const double* wholeMeshBox = nullptr);

  IdBufferRenderer(const IdBufferRenderer&) = delete;
  IdBufferRenderer& operator=(const IdBufferRenderer&) = delete;

  /// False when this window cannot open (an X window without a display would abort the program).
  bool canRender(std::string& why) const;

  /// Renders the view and sets visible[v] by the rule of Algorithms/IdBufferVisibility.h.
  void visibility(const CameraModel& model, const Eigen::Vector3d& direction, std::vector<unsigned char>& visible,
    const ParallelFor& parallel);

  /// The box of the triangles drawn (what ResetCameraClippingRange fits near and far to).
  std::array<double, 6> drawnBounds();

  /// Renders the view into the ID buffer. clippingBounds: the box near and far are fitted to (the whole mesh's,
  /// when this process draws only its part), nullptr: the triangles drawn.
  void render(const CameraModel& model, const Eigen::Vector3d& direction, const double* clippingBounds);

  /// The depth buffer of the last render, row by row from the bottom, as the ID buffer.
  std::vector<float> depth();

  /// Shows the background at the pixels marked in lost (won by another process's nearer triangle).
  void clearPixels(const std::vector<unsigned char>& lost);

  /// visible[v] for the vertices v < count by the rule of Algorithms/IdBufferVisibility.h, from the last render (0
  /// beyond).
  void markVisible(std::vector<unsigned char>& visible, std::size_t count, const ParallelFor& parallel);

private:
  const TriangleMeshView& Mesh;
  int Size;
  std::vector<std::int32_t> Canonical; ///< per vertex: the lowest-sorted vertex at exactly its position
  std::vector<std::int32_t> Corners;   ///< per triangle: its 3 corners' canonical vertices
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkRenderWindow> Window;
  vtkSmartPointer<vtkUnsignedCharArray> Pixels;
  double Projection[16] = {}; ///< world → normalised device coordinates of the last render
};

} // namespace adapters
} // namespace lps
