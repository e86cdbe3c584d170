// A fixed set of threads that runs one parallel loop after another without starting threads for each.
//
// The robust signature runs some 300 short loops (one sparse product each, about a millisecond): a runner that starts
// its threads for every loop, as VTK 9.2's STDThread backend of vtkSMPTools does, leaves the cores idle for much of
// that time. A pool's threads wait between loops instead. A loop is cut into the same chunks as that backend cuts it
// (n / (4 × threads) indices each, at least one), handed out in order to whichever thread is free, the calling
// thread included, so that a body's results do not depend on which runner ran it.
//
// Measured against oneTBB 2021.8 (task_arena + parallel_for, 2 threads): on 300 sparse products of a 100k-vertex
// mesh (0.35–0.57 ms each) TBB took 55–71 ms where this pool took 67–92 ms (best of 9, three runs); on 30 products
// of 1M rows they tie (72–75 against 74–79 ms). The pool is kept because `lps batch` runs its meshes in children
// made by fork(), where this pool starts threads of its own (sharedWorkerPool) and TBB is not supported, and
// because TBB's idle workers spin between loops (1.9–2.0 cores busy against 1.4–1.5 here), which takes a core
// from the other processes of a shared machine. TBB's chunks also differ from VTK's, which this pool copies.
#pragma once

#include "Types.h"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace lps
{

class WorkerPool
{
public:
  /// threads >= 1 take part in each loop: the caller and threads − 1 workers started here.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return this->Threads; }

  /// Runs body over [0, n) in chunks and returns when every chunk is done; rethrows the first exception a chunk
  /// threw (the chunks not yet started are then skipped). A loop started from inside a chunk (of any pool), or
  /// while another thread's loop holds the pool, runs on the calling thread as one range.
  void run(std::size_t n, const RangeBody& body);

  /// The chunk length run() uses for n indices.
  std::size_t grain(std::size_t n) const;

private:
  void work();
  void runChunks();

  const int Threads;
  std::vector<std::thread> Workers;
  std::mutex Busy; // held by the one loop being run

  std::mutex State; // guards what follows
  std::condition_variable Wake;
  std::condition_variable Finished;
  const RangeBody* Body = nullptr;
  std::size_t Count = 0;
  std::size_t Grain = 1;
  std::size_t Next = 0;       // the next chunk's first index
  std::size_t Generation = 0; // loops started
  int Running = 0;            // workers not yet done with the current loop
  std::exception_ptr Failure;
  bool Stopping = false;
};

/// The process-wide pool of `threads` threads (>= 1): started on first use, replaced when a later call asks for
/// another number (a loop running on the old one keeps it until done). A child made by fork() starts its own (the
/// parent's threads are not in it).
std::shared_ptr<WorkerPool> sharedWorkerPool(int threads);

} // namespace lps
