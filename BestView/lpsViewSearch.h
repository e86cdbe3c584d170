// The best view's search, serial and distributed, and its outputs: what vtkBestViewSelector::RequestData and
// RequestDistributed call once their inputs are read (the visibility rule chosen, f computed).
#pragma once

#include "DistributedSurface.h"
#include "ViewSphere.h"
#include "lpsVTKMeshConversion.h"

#include <vector>

class vtkAlgorithm;
class vtkBestViewSelector;
class vtkPolyData;

namespace lps
{
namespace adapters
{

/// How a view search ended: Cancelled is an abort (the filter succeeds with an empty output), Failed is reported.
enum class SearchEnd
{
  Done,
  Cancelled,
  Failed
};

/// What a view search found: the camera model, every view scored, and the vertices seen from the best view.
struct ViewSearchRun
{
  SearchEnd end = SearchEnd::Done;
  lps::CameraModel model;
  lps::ViewSearchResult result;
  std::vector<unsigned char> visible; ///< per vertex (serial) or per owned vertex (distributed)
  double seconds = 0.0;               ///< wall time of the search, rendering or ray casting included
};

/// A distributed run's steps stop together: false on every process when one could not go on (collective).
bool allCanGoOn(vtkAlgorithm* filter, const Communicator& group, bool ok);

/// The serial search: the camera model, the visibility rule (ray cast or ID buffer), the seed views, the search,
/// and the best view's vertices.
ViewSearchRun searchSerial(
  vtkBestViewSelector* filter, const TriangleMeshView& mesh, const std::vector<double>& f, int rule);

/// The search on a mesh spread over the processes (collective): every process evaluates the same views in the
/// same order, each on its own triangles (local, those at its owned vertices), and U is summed over the processes.
/// f: at the owned vertices; wholeVertices: of the whole mesh.
ViewSearchRun searchDistributed(vtkBestViewSelector* filter, const DistributedSurface& surface,
  const TriangleMeshView& local, const std::vector<double>& f, int rule, std::int64_t wholeVertices);

/// Output port 0: the input, Visible and ViewFunction (one value per point of output), the best view's field data
/// (BestViewVisibility: the VisibilityType of the rule used).
void writeMeshOutput(vtkPolyData* input, vtkPolyData* output, const std::vector<unsigned char>& visible,
  const std::vector<double>& f, const CameraModel& model, const ViewSearchResult& result, int visibilityRule);

/// Output port 1: every evaluated viewpoint with its score.
void writeViewsOutput(vtkPolyData* viewsOut, const CameraModel& model, const ViewSearchResult& result);

/// The distributed outputs: port 0 on every process, where every point of the piece gets its owner's values
/// (collective); port 1 on process 0 only. f: at the owned vertices.
void writeDistributedOutputs(const DistributedSurface& surface, vtkPolyData* input, vtkPolyData* output,
  vtkPolyData* viewsOut, const ViewSearchRun& run, const std::vector<double>& f, int rule);

} // namespace adapters
} // namespace lps
