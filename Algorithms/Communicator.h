// The collective operations the distributed algorithms need, injected by the caller: the VTK adapters implement it
// over vtkMultiProcessController (MPI under pvbatch / pvserver), the unit tests over threads of one process.
// Every method is collective: every process calls the same methods in the same order.
#pragma once

#include <cstdint>
#include <vector>

namespace lps
{

class Communicator
{
public:
  virtual ~Communicator() = default;

  virtual int rank() const = 0;
  virtual int size() const = 0;

  /// outgoing[r] goes to process r; returns incoming[r] from process r (outgoing has size() entries).
  virtual std::vector<std::vector<double>> allToAll(const std::vector<std::vector<double>>& outgoing) const = 0;
  virtual std::vector<std::vector<std::int64_t>> allToAll(
    const std::vector<std::vector<std::int64_t>>& outgoing) const = 0;

  // Reductions, through allToAll unless a transport has its own.
  /// True on every process when value is true on every process.
  virtual bool all(bool value) const;
  virtual double sum(double value) const;
  virtual std::int64_t sum(std::int64_t value) const;
  /// mine of process 0, then of process 1, ...: the same length from every process.
  virtual std::vector<double> allGather(const std::vector<double>& mine) const;
  /// The same, with any length from each process.
  virtual std::vector<double> allGatherVariable(const std::vector<double>& mine) const;
  /// Element-wise minimum over the processes, in place (the same length on every process).
  virtual void minimumInPlace(std::vector<float>& values) const;
  /// Element-wise maximum over the processes, in place (the same length on every process).
  virtual void maximumInPlace(std::vector<unsigned char>& values) const;
};

/// The one-process communicator: every collective returns this process's own values.
class SingleProcess final : public Communicator
{
public:
  int rank() const override { return 0; }
  int size() const override { return 1; }
  std::vector<std::vector<double>> allToAll(const std::vector<std::vector<double>>& outgoing) const override
  {
    return outgoing;
  }
  std::vector<std::vector<std::int64_t>> allToAll(const std::vector<std::vector<std::int64_t>>& outgoing) const override
  {
    return outgoing;
  }
};

} // namespace lps
