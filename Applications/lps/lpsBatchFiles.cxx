#include "lpsBatchFiles.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace lps
{
namespace cli
{
namespace fs = std::filesystem;

std::string temporaryName(const std::string& finalName)
{
  return "." + finalName + ".tmp-" + std::to_string(::getpid());
}

std::multimap<std::string, fs::path> leftTemporaries(const fs::path& folder)
{
  std::multimap<std::string, fs::path> left;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec))
  {
    const std::string name = entry.path().filename().string();
    const std::size_t mark = name.rfind(".tmp-");
    const std::string pid = mark == std::string::npos ? "" : name.substr(mark + 5);
    if (name.size() > 1 && name[0] == '.' && !pid.empty() &&
      std::all_of(pid.begin(), pid.end(), [](unsigned char c) { return std::isdigit(c); }))
    {
      left.emplace((folder / name.substr(1, mark - 1)).string(), entry.path());
    }
  }
  return left;
}

bool writeTextFile(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out)
  {
    std::cerr << "lps: error: cannot write '" << path << "'\n";
  }
  return static_cast<bool>(out);
}

bool writeTextFileAtomically(const fs::path& folder, const std::string& finalName, const std::string& text)
{
  PendingFiles file(folder);
  std::string error;
  if (!writeTextFile(file.add(finalName), text) || !file.commit(error))
  {
    std::cerr << "lps: error: " << error << "\n";
    return false;
  }
  return true;
}

std::optional<std::string> readTextFile(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

} // namespace cli
} // namespace lps
