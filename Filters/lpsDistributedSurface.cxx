#include "lpsDistributedSurface.h"

#include "lpsVTKMeshConversion.h"

#include <vtkAlgorithm.h>
#include <vtkCommunicator.h>
#include <vtkDataArray.h>
#include <vtkMultiProcessController.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <memory>
#include <string>

namespace lps
{
namespace adapters
{
namespace
{
constexpr int CountTag = 28417, DataTag = 28418; // the filters' messages, apart from ParaView's own

template<typename T>
void sendVector(vtkMultiProcessController* controller, const std::vector<T>& data, int remote)
{
  vtkIdType count = static_cast<vtkIdType>(data.size());
  controller->Send(&count, 1, remote, CountTag);
  if (count > 0)
  {
    controller->Send(data.data(), count, remote, DataTag);
  }
}

template<typename T>
std::vector<T> receiveVector(vtkMultiProcessController* controller, int remote)
{
  vtkIdType count = 0;
  controller->Receive(&count, 1, remote, CountTag);
  std::vector<T> data(static_cast<std::size_t>(count));
  if (count > 0)
  {
    controller->Receive(data.data(), count, remote, DataTag);
  }
  return data;
}

} // namespace

ProcessGroup::ProcessGroup(vtkMultiProcessController* controller)
  : Controller(controller)
{
  if (controller)
  {
    this->Rank = controller->GetLocalProcessId();
    this->Size = controller->GetNumberOfProcesses();
  }
}

bool ProcessGroup::all(bool value) const
{
  if (this->Size == 1)
  {
    return value;
  }
  int mine = value ? 1 : 0, result = 0;
  this->Controller->AllReduce(&mine, &result, 1, vtkCommunicator::MIN_OP);
  return result == 1;
}

bool allOrReport(vtkAlgorithm* filter, const Communicator& group, bool ok, const char* failed)
{
  const bool every = group.all(ok);
  if (!every && ok)
  {
    vtkErrorWithObjectMacro(
      filter, "Another process " << failed << " (see its message); process " << group.rank() << " stops too.");
  }
  return every;
}

double ProcessGroup::sum(double value) const
{
  if (this->Size == 1)
  {
    return value;
  }
  double result = 0.0;
  this->Controller->AllReduce(&value, &result, 1, vtkCommunicator::SUM_OP);
  return result;
}

std::int64_t ProcessGroup::sum(std::int64_t value) const
{
  if (this->Size == 1)
  {
    return value;
  }
  vtkTypeInt64 mine = value, result = 0;
  this->Controller->AllReduce(&mine, &result, 1, vtkCommunicator::SUM_OP);
  return result;
}

std::vector<double> ProcessGroup::allGather(const std::vector<double>& mine) const
{
  std::vector<double> all(mine.size() * this->Size);
  if (this->Size == 1)
  {
    return mine;
  }
  this->Controller->AllGather(mine.data(), all.data(), static_cast<vtkIdType>(mine.size()));
  return all;
}

std::vector<double> ProcessGroup::allGatherVariable(const std::vector<double>& mine) const
{
  if (this->Size == 1)
  {
    return mine;
  }
  vtkIdType count = static_cast<vtkIdType>(mine.size());
  std::vector<vtkIdType> counts(static_cast<std::size_t>(this->Size)), offsets(static_cast<std::size_t>(this->Size), 0);
  this->Controller->AllGather(&count, counts.data(), 1);
  for (int r = 1; r < this->Size; ++r)
  {
    offsets[r] = offsets[r - 1] + counts[r - 1];
  }
  std::vector<double> all(static_cast<std::size_t>(offsets.back() + counts.back()));
  this->Controller->AllGatherV(mine.data(), all.data(), count, counts.data(), offsets.data());
  return all;
}

void ProcessGroup::minimumInPlace(std::vector<float>& values) const
{
  if (this->Size == 1)
  {
    return;
  }
  std::vector<float> reduced(values.size());
  this->Controller->AllReduce(
    values.data(), reduced.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::MIN_OP);
  values.swap(reduced);
}

void ProcessGroup::maximumInPlace(std::vector<unsigned char>& values) const
{
  if (this->Size == 1)
  {
    return;
  }
  std::vector<unsigned char> reduced(values.size());
  this->Controller->AllReduce(
    values.data(), reduced.data(), static_cast<vtkIdType>(values.size()), vtkCommunicator::MAX_OP);
  values.swap(reduced);
}

template<typename T>
std::vector<std::vector<T>> ProcessGroup::trade(const std::vector<std::vector<T>>& outgoing) const
{
  std::vector<std::vector<T>> incoming(this->Size);
  for (int round = 0; round < this->Size; ++round)
  {
    const int partner = ((round - this->Rank) % this->Size + this->Size) % this->Size;
    if (partner == this->Rank)
    {
      incoming[partner] = outgoing[partner];
    }
    else if (this->Rank < partner)
    {
      sendVector(this->Controller, outgoing[partner], partner);
      incoming[partner] = receiveVector<T>(this->Controller, partner);
    }
    else
    {
      incoming[partner] = receiveVector<T>(this->Controller, partner);
      sendVector(this->Controller, outgoing[partner], partner);
    }
  }
  return incoming;
}

std::vector<std::vector<double>> ProcessGroup::allToAll(const std::vector<std::vector<double>>& outgoing) const
{
  return this->trade(outgoing);
}

std::vector<std::vector<std::int64_t>> ProcessGroup::allToAll(
  const std::vector<std::vector<std::int64_t>>& outgoing) const
{
  static_assert(sizeof(std::int64_t) == sizeof(vtkTypeInt64), "64-bit ids");
  std::vector<std::vector<vtkTypeInt64>> converted(outgoing.size());
  for (std::size_t r = 0; r < outgoing.size(); ++r)
  {
    converted[r].assign(outgoing[r].begin(), outgoing[r].end());
  }
  const std::vector<std::vector<vtkTypeInt64>> received = this->trade(converted);
  std::vector<std::vector<std::int64_t>> result(received.size());
  for (std::size_t r = 0; r < received.size(); ++r)
  {
    result[r].assign(received[r].begin(), received[r].end());
  }
  return result;
}

Distribution distributionOf(vtkMultiProcessController* controller, vtkPolyData* input)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return Distribution::Serial;
  }
  const bool holds = input->GetNumberOfCells() > 0;
  const std::int64_t holding = ProcessGroup(controller).sum(std::int64_t(holds ? 1 : 0));
  if (holding > 1)
  {
    return Distribution::Distributed;
  }
  return holds || holding == 0 ? Distribution::Serial : Distribution::Idle;
}

namespace
{
/// The distribution part of startSurface: Finished (idle, or refused), Serial or Distributed; nothing read.
SurfaceStart startByDistribution(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, int& finishedWith, const char* notDistributed)
{
  switch (distributionOf(controller, input))
  {
    case Distribution::Idle:
      output->ShallowCopy(input);
      finishedWith = 1;
      return SurfaceStart::Finished;
    case Distribution::Distributed:
      if (!notDistributed)
      {
        return SurfaceStart::Distributed;
      }
      vtkErrorWithObjectMacro(filter, << filter->GetClassName() << " does not run on a mesh spread over "
                                      << controller->GetNumberOfProcesses() << " processes: " << notDistributed
                                      << ". Apply it to the mesh before it is partitioned (D3), or in a serial "
                                         "pvpython; the 3DLPS, Context, segmentation and best-view filters do run "
                                         "distributed.");
      finishedWith = 0;
      return SurfaceStart::Finished;
    case Distribution::Serial:
      break;
  }
  return SurfaceStart::Serial;
}
} // namespace

SurfaceStart startSurface(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, const char* result, TriangleMeshView& mesh, int& finishedWith, const char* notDistributed)
{
  const SurfaceStart start = startByDistribution(filter, controller, input, output, finishedWith, notDistributed);
  if (start != SurfaceStart::Serial)
  {
    return start;
  }
  const SurfaceInput surface = readSurface(filter, input, result, mesh);
  if (surface != SurfaceInput::Ready)
  {
    finishedWith = requestResultOf(surface);
    return SurfaceStart::Finished;
  }
  return SurfaceStart::Serial;
}

SurfaceStart startPointSet(vtkAlgorithm* filter, vtkMultiProcessController* controller, vtkPolyData* input,
  vtkPolyData* output, int& finishedWith, const char* notDistributed)
{
  return startByDistribution(filter, controller, input, output, finishedWith, notDistributed);
}

bool readDistributedSurface(
  vtkAlgorithm* filter, vtkPolyData* piece, vtkMultiProcessController* controller, DistributedSurface& surface)
{
  const auto group = std::make_shared<const ProcessGroup>(controller);
  const int size = group->size(), rank = group->rank();

  TriangleMeshView mesh;
  std::string problem;
  try
  {
    mesh = toTriangleMesh(piece);
  }
  catch (const std::exception& e)
  {
    problem = std::string("cannot read the input piece: ") + e.what();
  }
  const vtkIdType n = piece->GetNumberOfPoints();
  const NonFinitePoints bad = nonFinitePoints(mesh.positions);
  if (problem.empty() && bad.count > 0)
  {
    problem = nonFiniteMessage(bad) + " of its piece; remove or fix those points first";
  }
  vtkDataArray* idArray = piece->GetPointData()->GetGlobalIds();
  std::vector<std::int64_t> pieceIds;
  if (idArray && problem.empty())
  {
    if (idArray->GetNumberOfComponents() != 1 || idArray->GetNumberOfTuples() != n)
    {
      problem = "the GlobalIds point array must have one component and one value per point";
    }
    else
    {
      pieceIds.resize(static_cast<std::size_t>(n));
      for (vtkIdType k = 0; k < n && problem.empty(); ++k)
      {
        const double id = idArray->GetTuple1(k);
        if (!(id >= 0.0) || id != std::floor(id))
        {
          problem = "the GlobalIds point array holds " + std::to_string(id) + "; ids must be integers ≥ 0";
        }
        pieceIds[k] = static_cast<std::int64_t>(id);
      }
    }
  }
  if (!problem.empty())
  {
    vtkErrorWithObjectMacro(filter, "Process " << rank << " of " << size << ": " << problem << ".");
  }
  if (!allOrReport(filter, *group, problem.empty(), "could not use its piece of the mesh"))
  {
    return false;
  }
  surface.build(group, mesh.positions, mesh.triangles, idArray ? &pieceIds : nullptr);
  return true;
}

bool readGatheredSurface(
  vtkAlgorithm* filter, vtkPolyData* piece, vtkMultiProcessController* controller, GatheredSurface& whole)
{
  DistributedSurface surface;
  if (!readDistributedSurface(filter, piece, controller, surface))
  {
    return false;
  }
  whole.gather(std::move(surface));
  return true;
}

} // namespace adapters
} // namespace lps
