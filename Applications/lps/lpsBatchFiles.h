// Files of lps batch written so that a killed run never leaves a half-written output under its final name: each is
// written under a temporary name (".NAME.tmp-PID") and renamed when complete.
#pragma once

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace lps
{
namespace cli
{

/// The temporary name under which finalName is written: ".finalName.tmp-PID".
std::string temporaryName(const std::string& finalName);

/// The temporaries that killed runs left in a folder, keyed by the path they were to be renamed to.
std::multimap<std::string, std::filesystem::path> leftTemporaries(const std::filesystem::path& folder);

/// Files written under temporary names and renamed to their final names together once all are complete; what is
/// not committed is removed.
class PendingFiles
{
public:
  explicit PendingFiles(std::filesystem::path folder)
    : Folder(std::move(folder))
  {
  }
  PendingFiles(const PendingFiles&) = delete;
  PendingFiles& operator=(const PendingFiles&) = delete;
  ~PendingFiles()
  {
    for (const auto& [temporary, final] : this->Files)
    {
      std::remove(temporary.c_str());
    }
  }

  /// The temporary path to write finalName's content to.
  std::string add(const std::string& finalName)
  {
    this->Files.emplace_back((this->Folder / temporaryName(finalName)).string(), (this->Folder / finalName).string());
    return this->Files.back().first;
  }

  bool commit(std::string& error)
  {
    for (const auto& [temporary, final] : this->Files)
    {
      if (std::rename(temporary.c_str(), final.c_str()) != 0)
      {
        error = "cannot rename '" + temporary + "' to '" + final + "': " + std::strerror(errno);
        return false;
      }
    }
    this->Files.clear();
    return true;
  }

private:
  std::filesystem::path Folder;
  std::vector<std::pair<std::string, std::string>> Files;
};

/// Writes text to path; false (message on stderr) on failure.
bool writeTextFile(const std::string& path, const std::string& text);

/// Writes one small file through a temporary name (the records and rows); false (message on stderr) on failure.
bool writeTextFileAtomically(
  const std::filesystem::path& folder, const std::string& finalName, const std::string& text);

/// The whole content of a file, or nothing when it cannot be read.
std::optional<std::string> readTextFile(const std::filesystem::path& path);

} // namespace cli
} // namespace lps
