#include "FaultAhead.h"
#include "LargePageAllocator.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <vector>

#include <sys/mman.h>
#include <unistd.h>

namespace
{
constexpr std::size_t Bytes = std::size_t(80) << 20;

/// How many of the buffer's pages are resident (mincore).
std::size_t residentPages(void* data, std::size_t bytes)
{
  const std::size_t page = static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  const std::uintptr_t first = (reinterpret_cast<std::uintptr_t>(data) + page - 1) / page * page;
  const std::uintptr_t last = (reinterpret_cast<std::uintptr_t>(data) + bytes) / page * page;
  std::vector<unsigned char> resident((last - first) / page);
  if (::mincore(reinterpret_cast<void*>(first), last - first, resident.data()) != 0)
  {
    return 0;
  }
  std::size_t count = 0;
  for (unsigned char r : resident)
  {
    count += r & 1;
  }
  return count;
}
} // namespace

TEST(FaultAhead, KeepsWhatTheBufferHolds)
{
  lps::LargeBuffer<std::uint32_t> buffer(Bytes / 4);
  for (std::size_t i = 0; i < buffer.size(); i += 1021)
  {
    buffer[i] = static_cast<std::uint32_t>(i * 2654435761u);
  }
  lps::FaultAhead ahead(buffer.data(), Bytes, 2);
  ahead.finish();
  for (std::size_t i = 0; i < buffer.size(); i += 1021)
  {
    ASSERT_EQ(buffer[i], static_cast<std::uint32_t>(i * 2654435761u)) << i;
  }
}

TEST(FaultAhead, FaultsAFreshBufferInWhereTheKernelCan)
{
  void* probe = std::aligned_alloc(4096, 4096);
  ASSERT_NE(probe, nullptr);
  const bool kernelCan = ::madvise(probe, 4096, MADV_POPULATE_WRITE) == 0; // Linux 5.14 and later
  std::free(probe);
  lps::LargeBuffer<char> buffer(Bytes);
  const std::size_t pages = Bytes / static_cast<std::size_t>(::sysconf(_SC_PAGESIZE));
  ASSERT_LT(residentPages(buffer.data(), Bytes), pages / 2); // fresh memory: the check below means something
  lps::FaultAhead ahead(buffer.data(), Bytes, 2);
  EXPECT_TRUE(ahead.running());
  ahead.finish();
  if (kernelCan)
  {
    EXPECT_GE(residentPages(buffer.data(), Bytes), pages - 2); // all but the partial pages at either end
  }
  // One thread asked for, or a small buffer: nothing runs.
  EXPECT_FALSE(lps::FaultAhead(buffer.data(), Bytes, 1).running());
  EXPECT_FALSE(lps::FaultAhead(buffer.data(), std::size_t(1) << 20, 2).running());
}
