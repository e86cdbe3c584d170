// An allocator for the big arrays (the Gaussian operator, the level buffers): on Linux, blocks of 4 MiB or more
// are 2 MiB-aligned and advised as transparent huge pages. First-touch page faults dominate the cost of a fresh
// 400 MB operator on the machines this project targets (measured: 0.74 s to zero 272 MB with 4 KiB pages, 0.03 s
// with huge pages once the kernel has them free); the memory itself is ordinary malloc memory either way.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lps
{

template<typename T>
struct LargePageAllocator
{
  using value_type = T;

  LargePageAllocator() = default;
  template<typename U>
  LargePageAllocator(const LargePageAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t count)
  {
    const std::size_t bytes = count * sizeof(T);
    void* block = nullptr;
#if defined(__linux__)
    constexpr std::size_t hugePage = std::size_t(2) << 20;
    if (bytes >= 2 * hugePage)
    {
      block = std::aligned_alloc(hugePage, (bytes + hugePage - 1) / hugePage * hugePage);
      if (block)
      {
        // Advice only (ignored where transparent huge pages are off); LPS_NO_HUGEPAGES=1 skips it, to measure.
        if (!std::getenv("LPS_NO_HUGEPAGES"))
        {
          madvise(block, bytes, MADV_HUGEPAGE);
        }
      }
    }
#endif
    if (!block)
    {
      block = std::malloc(bytes > 0 ? bytes : 1);
    }
    if (!block)
    {
      throw std::bad_alloc();
    }
    return static_cast<T*>(block);
  }

  void deallocate(T* block, std::size_t) noexcept
  {
    std::free(block);
  }

  template<typename U>
  bool operator==(const LargePageAllocator<U>&) const noexcept
  {
    return true;
  }
  template<typename U>
  bool operator!=(const LargePageAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// std::vector whose storage comes from LargePageAllocator.
template<typename T>
using LargeVector = std::vector<T, LargePageAllocator<T>>;

} // namespace lps
