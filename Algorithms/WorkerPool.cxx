#include "WorkerPool.h"

#include <algorithm>
#include <system_error>
#include <utility>

#include <pthread.h>

namespace lps
{
namespace
{
/// True on a thread while it runs a chunk: a loop it starts then runs on it alone (as vtkSMPTools does without
/// nested parallelism), which also keeps a chunk from waiting on the pool that runs it.
thread_local bool InsideChunk = false;
} // namespace

WorkerPool::WorkerPool(int threads)
  : Threads(std::max(1, threads))
{
  this->Workers.reserve(static_cast<std::size_t>(this->Threads - 1));
  try
  {
    for (int t = 1; t < this->Threads; ++t)
    {
      this->Workers.emplace_back([this] { this->work(); });
    }
  }
  catch (const std::system_error&)
  {
    // No more threads to be had: the ones started and the caller share the chunks, which stay the same.
  }
}

WorkerPool::~WorkerPool()
{
  {
    std::lock_guard<std::mutex> lock(this->State);
    this->Stopping = true;
  }
  this->Wake.notify_all();
  for (std::thread& worker : this->Workers)
  {
    worker.join();
  }
}

std::size_t WorkerPool::grain(std::size_t n) const
{
  return std::max<std::size_t>(1, n / (4 * static_cast<std::size_t>(this->Threads)));
}

void WorkerPool::run(std::size_t n, const RangeBody& body)
{
  if (n == 0)
  {
    return;
  }
  std::unique_lock<std::mutex> busy(this->Busy, std::defer_lock);
  if (InsideChunk || !busy.try_lock())
  {
    body(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(this->State);
    this->Body = &body;
    this->Count = n;
    this->Grain = this->grain(n);
    this->Next = 0;
    this->Failure = nullptr;
    this->Running = static_cast<int>(this->Workers.size());
    ++this->Generation;
  }
  this->Wake.notify_all();
  this->runChunks();
  std::exception_ptr failure;
  {
    std::unique_lock<std::mutex> lock(this->State);
    this->Finished.wait(lock, [this] { return this->Running == 0; });
    this->Body = nullptr;
    failure = std::exchange(this->Failure, nullptr);
  }
  if (failure)
  {
    std::rethrow_exception(failure);
  }
}

void WorkerPool::work()
{
  std::size_t seen = 0;
  std::unique_lock<std::mutex> lock(this->State);
  for (;;)
  {
    this->Wake.wait(lock, [&] { return this->Stopping || this->Generation != seen; });
    if (this->Stopping)
    {
      return;
    }
    seen = this->Generation;
    lock.unlock();
    this->runChunks();
    lock.lock();
    if (--this->Running == 0)
    {
      this->Finished.notify_one();
    }
  }
}

void WorkerPool::runChunks()
{
  const bool outer = std::exchange(InsideChunk, true);
  for (;;)
  {
    std::size_t begin = 0, end = 0;
    const RangeBody* body = nullptr;
    {
      std::lock_guard<std::mutex> lock(this->State);
      if (this->Failure || this->Next >= this->Count)
      {
        break;
      }
      begin = this->Next;
      end = std::min(this->Count, begin + this->Grain);
      this->Next = end;
      body = this->Body;
    }
    try
    {
      (*body)(begin, end);
    }
    catch (...)
    {
      std::lock_guard<std::mutex> lock(this->State);
      if (!this->Failure)
      {
        this->Failure = std::current_exception();
      }
    }
  }
  InsideChunk = outer;
}

namespace
{
struct SharedPool
{
  std::mutex Mutex;
  std::shared_ptr<WorkerPool> Pool;
};

SharedPool& shared()
{
  // Destroyed at exit (or when this library is unloaded), which stops and joins the threads.
  static SharedPool pool;
  static const bool forkHandled = [] {
    ::pthread_atfork([] { shared().Mutex.lock(); }, [] { shared().Mutex.unlock(); },
      [] {
        // The child has only the thread that forked: the pool's workers are not there to join, so the pool is
        // left unused (never destroyed) and the next loop starts a new one.
        static auto* abandoned = new std::vector<std::shared_ptr<WorkerPool>>(); // reachable: no leak reported
        SharedPool& s = shared();
        abandoned->push_back(std::move(s.Pool));
        s.Mutex.unlock();
      });
    return true;
  }();
  (void)forkHandled;
  return pool;
}
} // namespace

std::shared_ptr<WorkerPool> sharedWorkerPool(int threads)
{
  SharedPool& s = shared();
  std::lock_guard<std::mutex> lock(s.Mutex);
  if (!s.Pool || s.Pool->threads() != std::max(1, threads))
  {
    s.Pool = std::make_shared<WorkerPool>(threads);
  }
  return s.Pool;
}

} // namespace lps
