#include "WorkerPool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace
{
using Range = std::pair<std::size_t, std::size_t>;

std::vector<Range> rangesOf(lps::WorkerPool& pool, std::size_t n)
{
  std::mutex mutex;
  std::vector<Range> ranges;
  pool.run(n, [&](std::size_t begin, std::size_t end) {
    std::lock_guard<std::mutex> lock(mutex);
    ranges.emplace_back(begin, end);
  });
  std::sort(ranges.begin(), ranges.end());
  return ranges;
}
} // namespace

TEST(WorkerPool, CutsEveryLoopIntoTheChunksOfVtksThreadBackend)
{
  for (int threads : { 1, 2, 3 })
  {
    lps::WorkerPool pool(threads);
    for (std::size_t n : { 0, 1, 5, 11, 100, 1001 })
    {
      // vtkSMPTools' STDThread backend: chunks of n / (4 × threads) indices, at least 1, the last one shorter.
      const std::size_t grain = std::max<std::size_t>(1, n / (4 * static_cast<std::size_t>(threads)));
      EXPECT_EQ(pool.grain(n), grain);
      std::vector<Range> expected;
      for (std::size_t begin = 0; begin < n; begin += grain)
      {
        expected.emplace_back(begin, std::min(n, begin + grain));
      }
      EXPECT_EQ(rangesOf(pool, n), expected) << threads << " threads, n = " << n;
    }
  }
}

TEST(WorkerPool, RunsChunksOnSeveralThreadsAtOnce)
{
  lps::WorkerPool pool(2);
  std::mutex mutex;
  std::condition_variable changed;
  std::set<std::thread::id> inside;
  bool met = false;
  pool.run(8, [&](std::size_t, std::size_t) {
    std::unique_lock<std::mutex> lock(mutex);
    inside.insert(std::this_thread::get_id());
    met = met || inside.size() == 2;
    changed.notify_all();
    // Each chunk waits (at most 10 s) until two threads have been inside at the same time.
    changed.wait_for(lock, std::chrono::seconds(10), [&] { return met; });
    inside.erase(std::this_thread::get_id());
  });
  EXPECT_TRUE(met);
}

TEST(WorkerPool, ALoopStartedInsideAChunkRunsThereAsOneRange)
{
  lps::WorkerPool pool(2);
  std::atomic<int> inner{ 0 };
  std::atomic<bool> sameThread{ true };
  pool.run(4, [&](std::size_t, std::size_t) {
    const std::thread::id outer = std::this_thread::get_id();
    pool.run(10, [&](std::size_t begin, std::size_t end) {
      sameThread = sameThread && std::this_thread::get_id() == outer && begin == 0 && end == 10;
      ++inner;
    });
  });
  EXPECT_EQ(inner, 4);
  EXPECT_TRUE(sameThread);
}

TEST(WorkerPool, RethrowsAChunksExceptionAndStaysUsable)
{
  lps::WorkerPool pool(2);
  EXPECT_THROW(pool.run(100,
                 [](std::size_t begin, std::size_t end) {
                   if (begin <= 50 && 50 < end)
                   {
                     throw std::runtime_error("chunk failed");
                   }
                 }),
    std::runtime_error);
  std::atomic<std::size_t> sum{ 0 };
  pool.run(100, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
    {
      sum += i;
    }
  });
  EXPECT_EQ(sum, 4950u);
}

TEST(WorkerPool, CallersOnTwoThreadsBothGetEveryIndex)
{
  lps::WorkerPool pool(2);
  auto caller = [&pool](std::atomic<std::size_t>& sum) {
    for (int round = 0; round < 200; ++round)
    {
      pool.run(64, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
        {
          sum += i;
        }
      });
    }
  };
  std::atomic<std::size_t> a{ 0 }, b{ 0 };
  std::thread other(caller, std::ref(b));
  caller(a);
  other.join();
  EXPECT_EQ(a, 200u * 2016u);
  EXPECT_EQ(b, 200u * 2016u);
}

TEST(WorkerPool, TheSharedPoolFollowsTheThreadCount)
{
  const std::shared_ptr<lps::WorkerPool> two = lps::sharedWorkerPool(2);
  EXPECT_EQ(two->threads(), 2);
  EXPECT_EQ(lps::sharedWorkerPool(2), two);
  const std::shared_ptr<lps::WorkerPool> three = lps::sharedWorkerPool(3);
  EXPECT_EQ(three->threads(), 3);
  EXPECT_EQ(rangesOf(*two, 10).size(), 10u); // the replaced pool still runs the loops of whoever holds it
}

TEST(WorkerPool, AForkedChildRunsLoopsOnItsOwnPool)
{
  std::atomic<std::size_t> before{ 0 };
  lps::sharedWorkerPool(2)->run(100, [&](std::size_t begin, std::size_t end) { before += end - begin; });
  ASSERT_EQ(before, 100u);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0)
  {
    ::alarm(20); // a child waiting on its parent's threads would hang: it is killed instead, and the test fails
    std::atomic<std::size_t> count{ 0 };
    lps::sharedWorkerPool(2)->run(1000, [&](std::size_t begin, std::size_t end) { count += end - begin; });
    ::_exit(count == 1000 ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "child status " << status;
}
