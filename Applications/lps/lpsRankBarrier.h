// The ranks of `mpiexec lps batch`: which meshes this process computes, and the wait before the last rank writes
// the summary. No MPI library is linked: the launcher's environment names the rank, and a file lock orders them.
#pragma once

#include <filesystem>
#include <ostream>
#include <string>

namespace lps
{
namespace cli
{

/// This process's place among the ranks of mpiexec, from the launcher's environment (Open MPI, else PMI).
struct Rank
{
  int index = 0;
  int count = 1;
};

/// The rank from OMPI_COMM_WORLD_RANK/SIZE, else PMI_RANK/SIZE, else 0 of 1. Throws std::runtime_error when the
/// variables are set but are not a rank below a size ≥ 1.
Rank rankFromEnvironment();

/// Lets a rank exit only when every rank of its launch has computed its meshes. Launchers (Open MPI's mpiexec,
/// MPICH's) abort the whole job as soon as one process exits non-zero, which would cut the other ranks short.
/// Each rank holds a shared flock on .lps-batch/ranks.lock while it computes, then waits for the exclusive one
/// and writes summary.csv under it: the last to get it has every rank's rows. Where the launcher names the job
/// (PMIX_NAMESPACE, Open MPI's jobid), each rank also registers in .lps-batch/job-ID/ and waits for all of them
/// first, so that a rank which starts late cannot be overtaken before it has taken its shared lock.
class RankBarrier
{
public:
  /// Takes the shared lock on records/ranks.lock and registers the rank (throws std::runtime_error when it cannot).
  RankBarrier(const std::filesystem::path& records, const Rank& rank, std::ostream& terminal);
  RankBarrier(const RankBarrier&) = delete;
  RankBarrier& operator=(const RankBarrier&) = delete;
  ~RankBarrier();

  /// Waits (up to 10 minutes) for every rank to register, then for the exclusive lock.
  void waitForAllRanks();

private:
  int registeredRanks() const;

  int Lock;
  int Ranks;
  std::ostream& Terminal;
  std::filesystem::path JobFolder;
};

} // namespace cli
} // namespace lps
