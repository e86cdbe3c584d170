#include "Communicator.h"

namespace lps
{

bool Communicator::all(bool value) const
{
  const std::vector<std::vector<std::int64_t>> votes =
    this->allToAll(std::vector<std::vector<std::int64_t>>(this->size(), { value ? 1 : 0 }));
  for (const std::vector<std::int64_t>& vote : votes)
  {
    if (vote.front() == 0)
    {
      return false;
    }
  }
  return true;
}

double Communicator::sum(double value) const
{
  double total = 0.0;
  for (const double part : this->allGather({ value }))
  {
    total += part; // rank order on every process: the same total everywhere
  }
  return total;
}

std::int64_t Communicator::sum(std::int64_t value) const
{
  std::int64_t total = 0;
  for (const std::vector<std::int64_t>& part :
    this->allToAll(std::vector<std::vector<std::int64_t>>(this->size(), { value })))
  {
    total += part.front();
  }
  return total;
}

std::vector<double> Communicator::allGather(const std::vector<double>& mine) const
{
  std::vector<double> all;
  for (const std::vector<double>& part : this->allToAll(std::vector<std::vector<double>>(this->size(), mine)))
  {
    all.insert(all.end(), part.begin(), part.end());
  }
  return all;
}

} // namespace lps
