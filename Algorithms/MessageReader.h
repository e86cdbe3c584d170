// Reads a message of the distributed algorithms in the order it was written (push_back by push_back), so that no
// reader computes offsets into it by hand.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <vector>

namespace lps
{

template<typename T>
class MessageReader
{
public:
  explicit MessageReader(const std::vector<T>& message)
    : Message(message)
  {
  }
  explicit MessageReader(std::vector<T>&&) = delete; // it keeps a reference: the message must outlive it

  /// The next value.
  T next()
  {
    if (this->At >= this->Message.size())
    {
      throw std::out_of_range("MessageReader: read past the end of the message");
    }
    return this->Message[this->At++];
  }

  /// The next value as an index or count.
  std::size_t nextSize() { return static_cast<std::size_t>(this->next()); }

  /// The next count values.
  const T* take(std::size_t count)
  {
    if (count > this->Message.size() - this->At)
    {
      throw std::out_of_range("MessageReader: read past the end of the message");
    }
    const T* values = this->Message.data() + this->At;
    this->At += count;
    return values;
  }

  bool done() const { return this->At == this->Message.size(); }

private:
  const std::vector<T>& Message;
  std::size_t At = 0;
};

} // namespace lps
