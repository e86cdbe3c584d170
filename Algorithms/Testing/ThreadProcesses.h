// Processes as threads of one test, for the distributed algorithms' unit tests: each thread gets an lps::Communicator
// whose collectives meet the other threads' through shared memory between barriers (what MPI does across ranks).
#pragma once

#include "Communicator.h"

#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace lps
{
namespace test
{

/// A reusable barrier for a fixed number of threads.
class Barrier
{
public:
  explicit Barrier(int parties);
  void wait();

private:
  std::mutex Mutex;
  std::condition_variable Changed;
  int Parties, Arrived = 0, Generation = 0;
};

class ThreadProcesses
{
public:
  explicit ThreadProcesses(int count);

  /// Runs body(communicator of rank r) on one thread per rank and waits for all of them.
  void run(const std::function<void(const std::shared_ptr<const Communicator>& communicator)>& body);

  int size() const { return this->Count; }

private:
  class Rank;
  template<typename T>
  std::vector<std::vector<T>> allToAll(
    int rank, const std::vector<std::vector<T>>& outgoing, std::vector<std::vector<std::vector<T>>>& mailbox);

  int Count;
  Barrier Sync;
  std::vector<std::vector<std::vector<double>>> DoubleMail;        // [from][to]
  std::vector<std::vector<std::vector<std::int64_t>>> IntegerMail; // [from][to]
};

} // namespace test
} // namespace lps
