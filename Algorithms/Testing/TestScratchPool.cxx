#include "ScratchPool.h"

#include "WorkerPool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace lps
{
namespace
{

TEST(ScratchPool, LendsCleanArraysAndReusesThoseGivenBack)
{
  ScratchPool<int> pool(1000, -1);
  for (int round = 0; round < 5; ++round)
  {
    auto array = pool.acquire();
    ASSERT_EQ((*array).size(), 1000u);
    EXPECT_TRUE(std::all_of((*array).begin(), (*array).end(), [](int v) { return v == -1; }));
    array[round] = round;
    array[round] = -1; // given back clean
  }
  EXPECT_EQ(pool.created(), 1u);
  {
    auto first = pool.acquire();
    auto second = pool.acquire(); // while the first is lent: a second array
    EXPECT_NE(&*first, &*second);
  }
  EXPECT_EQ(pool.created(), 2u);
}

TEST(ScratchPool, ALeaseEndedByAnExceptionDoesNotGiveBackItsArray)
{
  ScratchPool<int> pool(100, 0);
  try
  {
    auto array = pool.acquire();
    array[7] = 3; // dirty, as a search cut short leaves it
    throw std::runtime_error("cut short");
  }
  catch (const std::runtime_error&)
  {
  }
  auto array = pool.acquire();
  EXPECT_EQ(pool.created(), 2u);
  EXPECT_EQ(array[7], 0);
}

TEST(ScratchPool, ALoopOfManyChunksAllocatesOneArrayPerThreadAtMost)
{
  for (const int threads : { 1, 2, 4 })
  {
    WorkerPool workers(threads);
    ScratchPool<double> pool(4096, 0.0);
    std::atomic<int> chunks{ 0 };
    workers.run(64, [&](std::size_t begin, std::size_t end) {
      auto array = pool.acquire();
      for (std::size_t i = begin; i < end; ++i)
      {
        array[i] += 1.0;
      }
      for (std::size_t i = begin; i < end; ++i)
      {
        array[i] = 0.0;
      }
      ++chunks;
    });
    EXPECT_GE(chunks.load(), 2 * threads); // 4 chunks a thread
    EXPECT_GE(pool.created(), 1u);
    EXPECT_LE(pool.created(), static_cast<std::size_t>(threads));
  }
}

} // namespace
} // namespace lps
