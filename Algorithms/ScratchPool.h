// Work arrays of one length and one clean value, lent to the chunks of parallel loops and taken back clean. A loop
// cut into many chunks (8 labels on 2 threads are 8 chunks) then allocates one array per chunk that runs at the same
// time, not one per chunk: at 2M faces each fresh array is 8–16 MB whose pages the kernel must clear first.
#pragma once

#include "LargePageAllocator.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <vector>

namespace lps
{

/// A pool of arrays of `length` values, each all `clean` whenever it is in the pool. Thread-safe.
///
/// Inputs: the arrays' length and clean value. A holder writes what it needs and must put back `clean` in every
/// value it wrote before the lease ends (checked by assert in builds with asserts on). A lease that ends while an
/// exception unwinds the stack frees its array instead: it may be dirty.
template<typename T>
class ScratchPool
{
public:
  ScratchPool(std::size_t length, T clean)
    : Length(length)
    , Clean(clean)
  {
  }
  ScratchPool(const ScratchPool&) = delete;
  ScratchPool& operator=(const ScratchPool&) = delete;

  /// One array, lent until the lease is destroyed.
  class Lease
  {
  public:
    Lease(ScratchPool& pool, std::unique_ptr<LargeVector<T>> array)
      : Pool(&pool)
      , Array(std::move(array))
      , Unwinding(std::uncaught_exceptions())
    {
    }
    Lease(Lease&&) noexcept = default;
    Lease& operator=(Lease&&) = delete;
    Lease(const Lease&) = delete;
    ~Lease()
    {
      if (this->Array && std::uncaught_exceptions() <= this->Unwinding)
      {
        this->Pool->giveBack(std::move(this->Array));
      }
    }
    LargeVector<T>& operator*() { return *this->Array; }
    T& operator[](std::size_t i) { return (*this->Array)[i]; }

  private:
    ScratchPool* Pool;
    std::unique_ptr<LargeVector<T>> Array;
    int Unwinding; // exceptions in flight when the lease began
  };

  /// A clean array: one given back earlier, or a new one.
  Lease acquire()
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (!this->Free.empty())
      {
        std::unique_ptr<LargeVector<T>> array = std::move(this->Free.back());
        this->Free.pop_back();
        return Lease(*this, std::move(array));
      }
      ++this->Created;
    }
    return Lease(*this, std::make_unique<LargeVector<T>>(this->Length, this->Clean));
  }

  /// How many arrays the pool has allocated so far.
  std::size_t created() const
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->Created;
  }

private:
  void giveBack(std::unique_ptr<LargeVector<T>> array)
  {
    assert(std::all_of(array->begin(), array->end(), [&](const T& value) { return value == this->Clean; }));
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Free.push_back(std::move(array));
  }

  const std::size_t Length;
  const T Clean;
  mutable std::mutex Mutex;
  std::vector<std::unique_ptr<LargeVector<T>>> Free;
  std::size_t Created = 0;
};

} // namespace lps
