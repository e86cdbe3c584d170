#include "lpsViewSearch.h"

#include "vtkBestViewSelector.h"

#include "BoxUnion.h"
#include "DistributedVisibility.h"
#include "RayVisibility.h"
#include "SeedViews.h"
#include "ViewSphere.h"
#include "lpsDistributedSurface.h"
#include "lpsIdBufferRenderer.h"
#include "lpsVTKMeshConversion.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDataObject.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkInformation.h>
#include <vtkInformationVector.h>
#include <vtkMultiProcessController.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace lps
{
namespace adapters
{
namespace
{
/// The view search's options as the filter's properties set them, for the serial and the distributed run (the
/// seed views are each run's own).
lps::ViewSearchOptions searchOptionsOf(vtkBestViewSelector* filter, const lps::CameraModel& model)
{
  lps::ViewSearchOptions options;
  options.candidates = filter->GetNumberOfCandidateViews();
  options.exhaustive = filter->GetExhaustive();
  options.toleranceDegrees = filter->GetSearchTolerance();
  if (filter->GetViewsFromAbove())
  {
    options.above = model.referenceUp.normalized();
  }
  return options;
}

vtkSmartPointer<vtkDoubleArray> newVectorArray(const char* name, const double* values, int components)
{
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(components);
  array->SetNumberOfTuples(1);
  array->SetTypedTuple(0, values);
  return array;
}

Eigen::Vector3d referenceUpOf(vtkBestViewSelector* filter)
{
  const double* up = filter->GetReferenceUp();
  return Eigen::Vector3d(up[0], up[1], up[2]);
}

/// The up mode on a camera model: the up (automaticUp() computes the automatic one only when it is asked for), and
/// whether the camera is rolled to it.
template<typename AutomaticUp>
void applyUpMode(vtkBestViewSelector* filter, lps::CameraModel& model, const AutomaticUp& automaticUp)
{
  if (filter->GetUpMode() == vtkBestViewSelector::UP_AUTOMATIC)
  {
    model.referenceUp = automaticUp();
  }
  model.rollToReferenceUp = filter->GetUpMode() != vtkBestViewSelector::UP_PRINCIPAL_AXIS;
}

/// Runs search(run), timed: lps::Cancelled ends it as Cancelled, any other exception is reported and ends it as
/// Failed; otherwise search says how it ended.
template<typename Search>
ViewSearchRun timedSearch(vtkBestViewSelector* filter, const Search& search)
{
  const auto start = std::chrono::steady_clock::now();
  ViewSearchRun run;
  try
  {
    run.end = search(run);
  }
  catch (const lps::Cancelled&)
  {
    run.end = SearchEnd::Cancelled;
  }
  catch (const std::exception& e)
  {
    vtkErrorWithObjectMacro(filter, "Best-view selection failed: " << e.what());
    run.end = SearchEnd::Failed;
  }
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return run;
}

} // namespace

/// A distributed run's steps stop together: false on every process when one could not go on (collective).
bool allCanGoOn(vtkAlgorithm* filter, const lps::Communicator& group, bool ok)
{
  return lps::adapters::allOrReport(filter, group, ok, "could not run best-view selection");
}

/// Output port 0: the input, Visible and ViewFunction (one value per point of output), the best view's field data
/// (BestViewVisibility: the VisibilityType of the rule used).
void writeMeshOutput(vtkPolyData* input, vtkPolyData* output, const std::vector<unsigned char>& visible,
  const std::vector<double>& f, const lps::CameraModel& model, const lps::ViewSearchResult& result, int visibilityRule)
{
  const vtkIdType n = input->GetNumberOfPoints();
  output->ShallowCopy(input);
  auto visibleArray = vtkSmartPointer<vtkUnsignedCharArray>::New();
  visibleArray->SetName("Visible");
  visibleArray->SetNumberOfTuples(n);
  std::copy(visible.begin(), visible.begin() + n, visibleArray->GetPointer(0));
  output->GetPointData()->AddArray(visibleArray);
  output->GetPointData()->AddArray(lps::adapters::newDoubleArray("ViewFunction", f.data(), n));
  // Field data: a copy, so that the input's field data stays as it was.
  auto fieldData = vtkSmartPointer<vtkFieldData>::New();
  fieldData->ShallowCopy(input->GetFieldData());
  const Eigen::Vector3d position = model.position(result.bestDirection), up = model.up(result.bestDirection);
  fieldData->AddArray(newVectorArray("BestViewPosition", position.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewFocalPoint", model.centre.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewUp", up.data(), 3));
  const Eigen::Vector3d referenceUp = model.referenceUp.normalized();
  fieldData->AddArray(newVectorArray("BestViewReferenceUp", referenceUp.data(), 3));
  fieldData->AddArray(newVectorArray("BestViewAngle", &model.viewAngleDegrees, 1));
  fieldData->AddArray(newVectorArray("BestViewScore", &result.bestScore, 1));
  const double evaluated = static_cast<double>(result.views.size());
  fieldData->AddArray(newVectorArray("ViewsEvaluated", &evaluated, 1));
  const double rule = visibilityRule;
  fieldData->AddArray(newVectorArray("BestViewVisibility", &rule, 1));
  output->SetFieldData(fieldData);
}

/// Output port 1: every evaluated viewpoint with its score.
void writeViewsOutput(vtkPolyData* viewsOut, const lps::CameraModel& model, const lps::ViewSearchResult& result)
{
  auto viewPoints = vtkSmartPointer<vtkPoints>::New();
  viewPoints->SetDataTypeToDouble();
  auto scores = vtkSmartPointer<vtkDoubleArray>::New();
  scores->SetName("ViewScore");
  auto candidate = vtkSmartPointer<vtkUnsignedCharArray>::New();
  candidate->SetName("Candidate");
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  for (const lps::EvaluatedView& view : result.views)
  {
    const vtkIdType id = viewPoints->InsertNextPoint(model.position(view.direction).data());
    vertices->InsertNextCell(1, &id);
    scores->InsertNextValue(view.score);
    candidate->InsertNextValue(view.candidate ? 1 : 0);
  }
  viewsOut->SetPoints(viewPoints);
  viewsOut->SetVerts(vertices);
  viewsOut->GetPointData()->AddArray(scores);
  viewsOut->GetPointData()->AddArray(candidate);
  viewsOut->GetPointData()->SetActiveScalars("ViewScore");
}

/// The serial search: the camera model, the visibility rule (ray cast or ID buffer), the seed views, the search,
/// and the best view's vertices.
ViewSearchRun searchSerial(
  vtkBestViewSelector* filter, const lps::adapters::TriangleMeshView& mesh, const std::vector<double>& f, int rule)
{
  return timedSearch(filter, [&](ViewSearchRun& run) {
    lps::CameraModel& model = run.model;
    std::vector<unsigned char>& visible = run.visible;
    model = lps::cameraModelOf(mesh.positions, filter->GetViewAngle(), referenceUpOf(filter));
    applyUpMode(filter, model, [&] { return lps::automaticUp(mesh.positions); });
    const bool seeded = !filter->GetExhaustive() && filter->GetNumberOfSeedViews() > 0;
    std::unique_ptr<lps::RayVisibility> rays; // the ray cast's hierarchy, and the seed views'
    if (rule == vtkBestViewSelector::VISIBILITY_RAY_CAST || seeded)
    {
      rays.reset(new lps::RayVisibility(mesh.positions, mesh.triangles));
    }
    std::unique_ptr<lps::adapters::IdBufferRenderer> renderer;
    if (rule == vtkBestViewSelector::VISIBILITY_ID_BUFFER)
    {
      renderer.reset(new lps::adapters::IdBufferRenderer(mesh, filter->GetImageSize()));
      std::string why;
      if (!renderer->canRender(why))
      {
        vtkErrorWithObjectMacro(filter, << why);
        return SearchEnd::Failed;
      }
    }
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const auto see = [&](const Eigen::Vector3d& d) {
      if (renderer)
      {
        renderer->visibility(model, d, visible, parallel);
      }
      else
      {
        visible = rays->visibleFrom(model.position(d), parallel);
      }
    };
    const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
      see(d);
      double u = 0.0;
      for (std::size_t v = 0; v < visible.size(); ++v)
      {
        u += visible[v] ? f[v] : 0.0;
      }
      return u;
    };
    lps::ViewSearchOptions options = searchOptionsOf(filter, model);
    if (seeded)
    {
      options.seeds = lps::heavyVertexSeeds(*rays, model, f,
        lps::seedVertexCount(rule == vtkBestViewSelector::VISIBILITY_RAY_CAST, mesh.positions.rows()),
        static_cast<std::size_t>(filter->GetNumberOfSeedViews()), parallel);
    }
    run.result = lps::searchBestView(score, options, lps::adapters::progressReporter(filter, 0.05, 0.95));
    see(run.result.bestDirection); // the best view's vertices
    return SearchEnd::Done;
  });
}

/// The search on a mesh spread over the processes (collective): every process evaluates the same views in the
/// same order, each on its own triangles (local, those at its owned vertices), and U is summed over the processes.
/// f: at the owned vertices; wholeVertices: of the whole mesh.
ViewSearchRun searchDistributed(vtkBestViewSelector* filter, const lps::DistributedSurface& surface,
  const lps::adapters::TriangleMeshView& local, const std::vector<double>& f, int rule, std::int64_t wholeVertices)
{
  const lps::Communicator& group = surface.group();
  const std::size_t owned = surface.ownedCount();
  return timedSearch(filter, [&](ViewSearchRun& run) {
    lps::CameraModel& model = run.model;
    std::vector<unsigned char>& visible = run.visible;
    model = lps::distributedCameraModel(surface, filter->GetViewAngle(), referenceUpOf(filter));
    applyUpMode(filter, model, [&] { return lps::distributedAutomaticUp(surface); });
    const bool seeded = !filter->GetExhaustive() && filter->GetNumberOfSeedViews() > 0;
    std::unique_ptr<lps::RayVisibility> rays; // over this process's triangles: the ray cast's and the seeds'
    std::unique_ptr<lps::DistributedRayCast> rayCast;
    if (rule == vtkBestViewSelector::VISIBILITY_RAY_CAST || seeded)
    {
      rays.reset(new lps::RayVisibility(local.positions, local.triangles));
    }
    if (rule == vtkBestViewSelector::VISIBILITY_RAY_CAST)
    {
      rayCast.reset(new lps::DistributedRayCast(surface, *rays));
    }
    std::unique_ptr<lps::adapters::IdBufferRenderer> renderer;
    std::array<double, 6> bounds;
    lps::CoincidentCopies copies;
    if (rule == vtkBestViewSelector::VISIBILITY_ID_BUFFER)
    {
      const std::array<double, 6> box = lps::wholeMeshBox(surface);
      renderer.reset(new lps::adapters::IdBufferRenderer(local, filter->GetImageSize(), box.data()));
      std::string why;
      const bool renders = renderer->canRender(why);
      if (!renders)
      {
        vtkErrorWithObjectMacro(filter, << why);
      }
      if (!allCanGoOn(filter, group, renders))
      {
        return SearchEnd::Failed;
      }
      // Near and far from the whole mesh's box, as the serial run fits them: the same depth for the same triangle
      // on every process, so that the depths compare.
      const std::array<double, 6> drawn = renderer->drawnBounds();
      bounds = lps::boxUnion(group.allGather(std::vector<double>(drawn.begin(), drawn.end())));
      copies.build(surface);
    }
    const lps::ParallelFor parallel = lps::adapters::smpParallelFor();
    const auto see = [&](const Eigen::Vector3d& d) {
      if (rayCast)
      {
        rayCast->visibleFrom(model.position(d), visible, parallel);
        return;
      }
      renderer->render(model, d, bounds.data());
      renderer->clearPixels(lps::lostPixels(group, renderer->depth()));
      renderer->markVisible(visible, owned, parallel);
      copies.combine(visible);
    };
    const lps::ViewScore score = [&](const Eigen::Vector3d& d) {
      see(d);
      double u = 0.0;
      for (std::size_t v = 0; v < owned; ++v)
      {
        u += visible[v] ? f[v] : 0.0;
      }
      return lps::sumViewScore(group, u, filter->GetAbortExecute());
    };
    lps::ViewSearchOptions options = searchOptionsOf(filter, model);
    if (seeded)
    {
      options.seeds = lps::distributedHeavyVertexSeeds(surface, *rays, model, f,
        lps::seedVertexCount(rule == vtkBestViewSelector::VISIBILITY_RAY_CAST, wholeVertices),
        static_cast<std::size_t>(filter->GetNumberOfSeedViews()), parallel);
    }
    run.result = lps::searchBestView(score, options, [filter](double fraction) {
      filter->UpdateProgress(0.05 + 0.9 * fraction);
      return true; // stopping is decided together, in score
    });
    see(run.result.bestDirection); // the best view's vertices
    return SearchEnd::Done;
  });
}

/// The distributed outputs: port 0 on every process, where every point of the piece gets its owner's values
/// (collective); port 1 on process 0 only. f: at the owned vertices.
void writeDistributedOutputs(const lps::DistributedSurface& surface, vtkPolyData* input, vtkPolyData* output,
  vtkPolyData* viewsOut, const ViewSearchRun& run, const std::vector<double>& f, int rule)
{
  const std::size_t owned = surface.ownedCount();
  const std::vector<std::int64_t>& pieceRowOf = surface.ownedPieceRows();
  const std::size_t n = static_cast<std::size_t>(input->GetNumberOfPoints());
  std::vector<double> pieceVisible(n, 0.0), pieceFunction(n, 0.0);
  for (std::size_t v = 0; v < owned; ++v)
  {
    pieceVisible[static_cast<std::size_t>(pieceRowOf[v])] = run.visible[v];
    pieceFunction[static_cast<std::size_t>(pieceRowOf[v])] = f[v];
  }
  surface.completePiece(pieceVisible.data(), 1);
  surface.completePiece(pieceFunction.data(), 1);
  const std::vector<unsigned char> visibleAtPoints(pieceVisible.begin(), pieceVisible.end());
  writeMeshOutput(input, output, visibleAtPoints, pieceFunction, run.model, run.result, rule);
  if (surface.group().rank() == 0)
  {
    writeViewsOutput(viewsOut, run.model, run.result);
  }
}

} // namespace adapters
} // namespace lps
