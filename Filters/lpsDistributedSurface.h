// The distributed filters' side of a mesh spread over the processes of a vtkMultiProcessController (pvbatch /
// pvserver under mpiexec): the controller as an lps::Communicator, how a filter tells a serial run from a
// distributed one, and the reading of each process's piece into an lps::DistributedSurface (DistributedSurface.h:
// ownership, triangles and halo, in the core). Everything here is collective: every process calls the same
// functions in the same order.
#pragma once

#include "Communicator.h"
#include "DistributedSurface.h"
#include "GatheredSurface.h"
#include "lpsVTKMeshConversion.h"

#include <vector>

class vtkAlgorithm;
class vtkDataArray;
class vtkMultiProcessController;
class vtkPolyData;

namespace lps
{
namespace adapters
{

/// lps::Communicator over any vtkMultiProcessController (none, or one process: a single process).
class ProcessGroup final : public Communicator
{
public:
  explicit ProcessGroup(vtkMultiProcessController* controller);

  int rank() const override { return this->Rank; }
  int size() const override { return this->Size; }

  /// A pairwise schedule: in round s, process p trades with (s − p) mod size, the lower rank sending first, so
  /// blocking sends never deadlock.
  std::vector<std::vector<double>> allToAll(const std::vector<std::vector<double>>& outgoing) const override;
  std::vector<std::vector<std::int64_t>> allToAll(
    const std::vector<std::vector<std::int64_t>>& outgoing) const override;

  // The controller's own reductions.
  bool all(bool value) const override;
  double sum(double value) const override;
  std::int64_t sum(std::int64_t value) const override;
  std::vector<double> allGather(const std::vector<double>& mine) const override;
  std::vector<double> allGatherVariable(const std::vector<double>& mine) const override;
  void minimumInPlace(std::vector<float>& values) const override;
  void maximumInPlace(std::vector<unsigned char>& values) const override;

private:
  template<typename T>
  std::vector<std::vector<T>> trade(const std::vector<std::vector<T>>& outgoing) const;

  vtkMultiProcessController* Controller;
  int Rank = 0, Size = 1;
};

/// all(ok), and where this process was ok but another was not, an error on filter: "Another process <failed>
/// (see its message); process R stops too." (the process that failed has reported why). Collective.
bool allOrReport(vtkAlgorithm* filter, const Communicator& group, bool ok, const char* failed);

/// How a filter runs under controller: on its own (one process, or one process holding all the cells; the others
/// hold none and pass their empty input on), or distributed. Collective when there are several processes.
enum class Distribution
{
  Serial,
  Idle,       ///< another process holds the whole mesh: pass the empty input through, silently
  Distributed ///< several processes hold cells
};
Distribution distributionOf(vtkMultiProcessController* controller, vtkPolyData* input);

/// How every surface filter starts, after its parameter checks (collective): Finished when this process is Idle
/// (its empty input passed on, finishedWith 1), its serial input is empty or unreadable (readSurface's warning or
/// error, finishedWith 1 or 0), or the mesh is spread over several processes and the filter does not run
/// distributed (notDistributed: why not, reported with what to do; finishedWith 0); Serial with mesh read;
/// Distributed with the piece left to readDistributedSurface, which reads it on every process together.
/// The filters without a Controller of their own pass vtkMultiProcessController::GetGlobalController().
enum class SurfaceStart
{
  Finished,
  Serial,
  Distributed
};
SurfaceStart startSurface(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const char* result, TriangleMeshView& mesh, int& finishedWith,
  const char* notDistributed = nullptr);

/// startSurface for a filter that needs its input's points only (the matcher: a point set with a signature is
/// enough): Finished or Serial, nothing read; the filter reads what it needs itself.
SurfaceStart startPointSet(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, int& finishedWith, const char* notDistributed);

/// Reads this process's piece (its triangles, finite positions, the GlobalIds point array when it has one) and
/// builds surface over controller. Returns false on every process when the piece of any process cannot be used;
/// the process at fault reports why through filter's error event, the others that another process failed.
bool readDistributedSurface(
  vtkAlgorithm* filter, vtkPolyData* piece, vtkMultiProcessController* controller, DistributedSurface& surface);

/// readDistributedSurface, then the piece gathered whole onto process 0 (GatheredSurface.h). Collective.
bool readGatheredSurface(
  vtkAlgorithm* filter, vtkPolyData* piece, vtkMultiProcessController* controller, GatheredSurface& whole);

} // namespace adapters
} // namespace lps
