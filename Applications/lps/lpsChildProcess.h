// What lps batch needs to run each mesh in a child process: its stderr kept, and the pipe the child reports on.
#pragma once

#include <iostream>
#include <sstream>
#include <streambuf>
#include <string>
#include <vector>

namespace lps
{
namespace cli
{

/// While it lives, what is written to std::cerr is kept instead of shown.
class StderrCapture
{
public:
  StderrCapture()
    : Saved(std::cerr.rdbuf(this->Buffer.rdbuf()))
  {
  }
  StderrCapture(const StderrCapture&) = delete;
  StderrCapture& operator=(const StderrCapture&) = delete;
  ~StderrCapture() { std::cerr.rdbuf(this->Saved); }

  std::vector<std::string> lines() const
  {
    std::vector<std::string> lines;
    std::istringstream text(this->Buffer.str());
    for (std::string line; std::getline(text, line);)
    {
      if (!line.empty())
      {
        lines.push_back(line);
      }
    }
    return lines;
  }

private:
  std::ostringstream Buffer;
  std::streambuf* Saved;
};

/// Writes all of text to fd (a pipe), however the kernel splits it; stops when the reader is gone.
void writeAll(int fd, const std::string& text);

/// Everything fd (a pipe) gives until its writer closes it.
std::string readAll(int fd);

} // namespace cli
} // namespace lps
