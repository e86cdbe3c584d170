#include "lpsChildProcess.h"

#include <cerrno>

#include <unistd.h>

namespace lps
{
namespace cli
{

void writeAll(int fd, const std::string& text)
{
  std::size_t done = 0;
  while (done < text.size())
  {
    const ssize_t written = ::write(fd, text.data() + done, text.size() - done);
    if (written < 0 && errno == EINTR)
    {
      continue;
    }
    if (written <= 0)
    {
      return;
    }
    done += static_cast<std::size_t>(written);
  }
}

std::string readAll(int fd)
{
  std::string text;
  char buffer[4096];
  while (true)
  {
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got < 0 && errno == EINTR)
    {
      continue;
    }
    if (got <= 0)
    {
      return text;
    }
    text.append(buffer, static_cast<std::size_t>(got));
  }
}

} // namespace cli
} // namespace lps
