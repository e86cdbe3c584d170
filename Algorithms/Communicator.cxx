#include "Communicator.h"

#include <algorithm>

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

std::vector<double> Communicator::allGatherVariable(const std::vector<double>& mine) const
{
  return this->allGather(mine); // allGather's default takes any length
}

void Communicator::minimumInPlace(std::vector<float>& values) const
{
  const std::vector<std::vector<double>> all =
    this->allToAll(std::vector<std::vector<double>>(this->size(), std::vector<double>(values.begin(), values.end())));
  for (const std::vector<double>& theirs : all)
  {
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = std::min(values[i], static_cast<float>(theirs[i])); // a float survives double exactly
    }
  }
}

void Communicator::maximumInPlace(std::vector<unsigned char>& values) const
{
  const std::vector<std::vector<std::int64_t>> all = this->allToAll(
    std::vector<std::vector<std::int64_t>>(this->size(), std::vector<std::int64_t>(values.begin(), values.end())));
  for (const std::vector<std::int64_t>& theirs : all)
  {
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      values[i] = std::max(values[i], static_cast<unsigned char>(theirs[i]));
    }
  }
}

} // namespace lps
