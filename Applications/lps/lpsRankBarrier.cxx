#include "lpsRankBarrier.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

namespace lps
{
namespace cli
{
namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}
} // namespace

Rank rankFromEnvironment()
{
  for (const auto& [rankVariable, sizeVariable] :
    { std::pair("OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"), std::pair("PMI_RANK", "PMI_SIZE") })
  {
    const char* rank = std::getenv(rankVariable);
    const char* size = std::getenv(sizeVariable);
    if (!rank || !size)
    {
      continue;
    }
    char* rankEnd = nullptr;
    char* sizeEnd = nullptr;
    const long index = std::strtol(rank, &rankEnd, 10);
    const long count = std::strtol(size, &sizeEnd, 10);
    if (*rank == '\0' || *rankEnd != '\0' || *size == '\0' || *sizeEnd != '\0' || count < 1 || index < 0 ||
      index >= count)
    {
      throw std::runtime_error(
        std::string(rankVariable) + "=" + rank + " and " + sizeVariable + "=" + size + " are not a rank and a size");
    }
    return { static_cast<int>(index), static_cast<int>(count) };
  }
  return {};
}

RankBarrier::RankBarrier(const fs::path& records, const Rank& rank, std::ostream& terminal)
  : Lock(::open((records / "ranks.lock").c_str(), O_RDWR | O_CREAT, 0644))
  , Ranks(rank.count)
  , Terminal(terminal)
{
  if (this->Lock < 0 || ::flock(this->Lock, LOCK_SH) != 0)
  {
    throw std::runtime_error("cannot lock '" + (records / "ranks.lock").string() + "': " + std::strerror(errno));
  }
  const char* job = std::getenv("PMIX_NAMESPACE");
  job = job ? job : std::getenv("OMPI_MCA_ess_base_jobid");
  if (rank.count > 1 && job && *job)
  {
    std::string name = job;
    std::replace_if(
      name.begin(), name.end(), [](unsigned char c) { return !std::isalnum(c); }, '_');
    this->JobFolder = records / ("job-" + name);
    std::error_code ec;
    fs::create_directories(this->JobFolder, ec);
    std::ofstream(this->JobFolder / ("rank-" + std::to_string(rank.index)));
  }
}

RankBarrier::~RankBarrier()
{
  ::close(this->Lock);
}

void RankBarrier::waitForAllRanks()
{
  if (!this->JobFolder.empty())
  {
    const auto start = Clock::now();
    int registered = 0;
    while ((registered = this->registeredRanks()) < this->Ranks && secondsSince(start) < 600)
    {
      ::usleep(50000);
    }
    if (registered < this->Ranks)
    {
      this->Terminal << "lps: warning: only " << registered << " of " << this->Ranks
                     << " ranks started in 10 minutes; writing the summary without waiting for the others\n";
    }
  }
  ::flock(this->Lock, LOCK_EX); // converting gives the shared lock up first, so two waiting ranks cannot deadlock
  if (!this->JobFolder.empty())
  {
    std::error_code ec;
    fs::remove_all(this->JobFolder, ec); // every rank is past its wait now: none reads the folder again
  }
}

int RankBarrier::registeredRanks() const
{
  std::error_code ec;
  int count = 0;
  for (auto it = fs::directory_iterator(this->JobFolder, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
  {
    ++count;
  }
  return count;
}

} // namespace cli
} // namespace lps
