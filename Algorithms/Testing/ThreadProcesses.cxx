#include "ThreadProcesses.h"

#include <stdexcept>
#include <thread>

namespace lps
{
namespace test
{

Barrier::Barrier(int parties)
  : Parties(parties)
{
}

void Barrier::wait()
{
  std::unique_lock<std::mutex> lock(this->Mutex);
  const int generation = this->Generation;
  if (++this->Arrived == this->Parties)
  {
    this->Arrived = 0;
    ++this->Generation;
    this->Changed.notify_all();
    return;
  }
  this->Changed.wait(lock, [&] { return generation != this->Generation; });
}

class ThreadProcesses::Rank final : public Communicator
{
public:
  Rank(ThreadProcesses& processes, int rank)
    : Processes(processes)
    , Me(rank)
  {
  }
  int rank() const override { return this->Me; }
  int size() const override { return this->Processes.Count; }
  std::vector<std::vector<double>> allToAll(const std::vector<std::vector<double>>& outgoing) const override
  {
    return this->Processes.allToAll(this->Me, outgoing, this->Processes.DoubleMail);
  }
  std::vector<std::vector<std::int64_t>> allToAll(const std::vector<std::vector<std::int64_t>>& outgoing) const override
  {
    return this->Processes.allToAll(this->Me, outgoing, this->Processes.IntegerMail);
  }

private:
  ThreadProcesses& Processes;
  int Me;
};

ThreadProcesses::ThreadProcesses(int count)
  : Count(count)
  , Sync(count)
  , DoubleMail(count, std::vector<std::vector<double>>(count))
  , IntegerMail(count, std::vector<std::vector<std::int64_t>>(count))
{
}

template<typename T>
std::vector<std::vector<T>> ThreadProcesses::allToAll(
  int rank, const std::vector<std::vector<T>>& outgoing, std::vector<std::vector<std::vector<T>>>& mailbox)
{
  if (static_cast<int>(outgoing.size()) != this->Count)
  {
    throw std::invalid_argument("allToAll: one outgoing message per process");
  }
  mailbox[rank] = outgoing; // each thread writes its own row only
  this->Sync.wait();
  std::vector<std::vector<T>> incoming(this->Count);
  for (int r = 0; r < this->Count; ++r)
  {
    incoming[r] = mailbox[r][rank];
  }
  this->Sync.wait(); // every thread has read before any writes again
  return incoming;
}

void ThreadProcesses::run(const std::function<void(const std::shared_ptr<const Communicator>& communicator)>& body)
{
  std::vector<std::thread> threads;
  for (int r = 0; r < this->Count; ++r)
  {
    threads.emplace_back([this, &body, r] { body(std::make_shared<const Rank>(*this, r)); });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
}

} // namespace test
} // namespace lps
