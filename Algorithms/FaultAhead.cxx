#include "FaultAhead.h"

#include <algorithm>
#include <cstdint>
#include <system_error>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace lps
{

FaultAhead::FaultAhead(void* data, std::size_t bytes, int threads)
{
#if defined(__linux__) && defined(MADV_POPULATE_WRITE)
  if (threads < 2 || bytes < (std::size_t(64) << 20) || !data)
  {
    return;
  }
  const std::uintptr_t page = static_cast<std::uintptr_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  if (first >= last)
  {
    return;
  }
  try
  {
    this->Worker = std::thread([this, first, last] {
      constexpr std::uintptr_t Step = std::uintptr_t(2) << 20;
      for (std::uintptr_t at = first; at < last && !this->Stop.load(std::memory_order_relaxed); at += Step)
      {
        if (::madvise(reinterpret_cast<void*>(at), std::min(Step, last - at), MADV_POPULATE_WRITE) != 0)
        {
          return; // an older kernel, or no memory: the owner's writes fault the pages in as usual
        }
      }
    });
  }
  catch (const std::system_error&)
  {
    // No thread to be had: nothing ahead.
  }
#else
  (void)data;
  (void)bytes;
  (void)threads;
#endif
}

void FaultAhead::finish()
{
  if (this->Worker.joinable())
  {
    this->Worker.join();
  }
}

FaultAhead::~FaultAhead()
{
  this->Stop = true;
  this->finish();
}

} // namespace lps
