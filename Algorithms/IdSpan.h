// A read-only view of 64-bit ids (polygon offsets and corners) in storage the caller owns: a std::vector, or a VTK
// cell array's own arrays, which the segmentation then reads without a copy (at 2M faces the copy and its page
// faults took 0.11 s of a 1.7 s run).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace lps
{

class IdSpan
{
public:
  IdSpan() = default;
  IdSpan(const std::int64_t* data, std::size_t size)
    : Data(data)
    , Size(size)
  {
  }
  // Implicit: every caller that holds a std::vector passes it as before.
  IdSpan(const std::vector<std::int64_t>& values) // NOLINT(google-explicit-constructor)
    : Data(values.data())
    , Size(values.size())
  {
  }

  std::size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  const std::int64_t* data() const { return this->Data; }
  const std::int64_t* begin() const { return this->Data; }
  const std::int64_t* end() const { return this->Data + this->Size; }
  std::int64_t operator[](std::size_t i) const { return this->Data[i]; }
  std::int64_t front() const { return this->Data[0]; }
  std::int64_t back() const { return this->Data[this->Size - 1]; }

private:
  const std::int64_t* Data = nullptr;
  std::size_t Size = 0;
};

} // namespace lps
