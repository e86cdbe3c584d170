// The first touch of a large, fresh output buffer moved onto a spare core while the work that fills it starts.
//
// The robust context's 150 MB output (100k vertices) cost a fifth of a run in page faults on its first write, most
// of it after phases that keep one core busy and the other idle (the coarse factorisation, say). A FaultAhead faults
// the pages in on a thread of its own meanwhile, with MADV_POPULATE_WRITE (Linux 5.14 and later), which maps them
// writable without writing: the owner may write into the buffer at the same time. Elsewhere it does nothing.
#pragma once

#include <atomic>
#include <cstddef>
#include <thread>

namespace lps
{

class FaultAhead
{
public:
  /// Starts on [data, data + bytes) when threads > 1 (the thread count the caller runs on) and the buffer is large
  /// enough to matter (64 MiB).
  FaultAhead(void* data, std::size_t bytes, int threads);
  /// Stops at the next 2 MiB and waits for the thread.
  ~FaultAhead();
  /// Waits until every page is faulted in (or the thread gave up).
  void finish();
  /// Whether a thread was started.
  bool running() const { return this->Worker.joinable(); }
  FaultAhead(const FaultAhead&) = delete;
  FaultAhead& operator=(const FaultAhead&) = delete;

private:
  std::atomic<bool> Stop{ false };
  std::thread Worker;
};

} // namespace lps
