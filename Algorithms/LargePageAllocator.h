// An allocator for the big arrays (the Gaussian operator, the level buffers): on Linux, blocks of 4 MiB or more
// are 2 MiB-aligned and advised as transparent huge pages. First-touch page faults dominate the cost of a fresh
// 400 MB operator on the machines this project targets (measured: 0.74 s to zero 272 MB with 4 KiB pages, 0.03 s
// with huge pages once the kernel has them free); the memory itself is ordinary malloc memory either way.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace lps
{

/// Whether memory is advised as huge pages: unless LPS_NO_HUGEPAGES is set in the environment (to measure).
inline bool hugePagesAdvised()
{
  return !std::getenv("LPS_NO_HUGEPAGES");
}

/// Advises [block, block + bytes) as transparent huge pages on Linux (advice only: ignored where they are off),
/// when hugePagesAdvised().
inline void adviseHugePages(void* block, std::size_t bytes)
{
#if defined(__linux__)
  if (block && bytes > 0 && hugePagesAdvised())
  {
    madvise(block, bytes, MADV_HUGEPAGE);
  }
#else
  (void)block;
  (void)bytes;
#endif
}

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
      adviseHugePages(block, bytes);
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

/// Storage of `size` values, left uninitialised: for buffers whose every value is written before it is read, so that
/// their pages are first touched (the cost, above) where they are first written, by every thread of a parallel loop,
/// not by one thread zeroing them all. From LargePageAllocator; on Linux a buffer of 32 MiB or more is a mapping of
/// its own, handed back to the kernel when released: a work buffer freed inside a heap that keeps what it frees (as
/// the lps program's does) would leave a hole that a larger allocation after it could not use.
template<typename T>
class LargeBuffer
{
  static_assert(std::is_trivially_default_constructible<T>::value && std::is_trivially_destructible<T>::value,
    "LargeBuffer holds plain values");

public:
  LargeBuffer() = default;
  explicit LargeBuffer(std::size_t size)
    : Size(size)
  {
    if (size == 0)
    {
      return;
    }
#if defined(__linux__)
    const std::size_t bytes = size * sizeof(T);
    if (bytes >= (std::size_t(32) << 20))
    {
      void* block = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (block != MAP_FAILED)
      {
        adviseHugePages(block, bytes);
        this->Data = static_cast<T*>(block);
        this->Mapped = true;
        return;
      }
    }
#endif
    this->Data = LargePageAllocator<T>().allocate(size);
  }
  ~LargeBuffer()
  {
    this->release();
  }
  LargeBuffer(LargeBuffer&& other) noexcept
    : Data(std::exchange(other.Data, nullptr))
    , Size(std::exchange(other.Size, 0))
    , Mapped(std::exchange(other.Mapped, false))
  {
  }
  LargeBuffer& operator=(LargeBuffer&& other) noexcept
  {
    if (this != &other)
    {
      this->release();
      this->Data = std::exchange(other.Data, nullptr);
      this->Size = std::exchange(other.Size, 0);
      this->Mapped = std::exchange(other.Mapped, false);
    }
    return *this;
  }
  LargeBuffer(const LargeBuffer&) = delete;
  LargeBuffer& operator=(const LargeBuffer&) = delete;

  T* data()
  {
    return this->Data;
  }
  const T* data() const
  {
    return this->Data;
  }
  std::size_t size() const
  {
    return this->Size;
  }
  bool empty() const
  {
    return this->Size == 0;
  }
  T& operator[](std::size_t i)
  {
    return this->Data[i];
  }
  const T& operator[](std::size_t i) const
  {
    return this->Data[i];
  }

private:
  void release()
  {
#if defined(__linux__)
    if (this->Mapped)
    {
      munmap(this->Data, this->Size * sizeof(T));
      return;
    }
#endif
    if (this->Data)
    {
      LargePageAllocator<T>().deallocate(this->Data, this->Size);
    }
  }

  T* Data = nullptr;
  std::size_t Size = 0;
  bool Mapped = false; ///< a mapping of its own (munmap), else LargePageAllocator's
};

} // namespace lps
