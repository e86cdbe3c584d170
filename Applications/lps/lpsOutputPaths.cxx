#include "lpsOutputPaths.h"

#include "lpsArguments.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include <unistd.h>

namespace lps
{
namespace cli
{

void checkOutputPath(const std::string& path, const std::string& option, const std::vector<std::string>& extensions)
{
  namespace fs = std::filesystem;
  if (path.empty())
  {
    throw UsageError(option + " needs a file name");
  }
  std::error_code ec;
  if (fs::is_directory(path, ec))
  {
    throw UsageError(option + " '" + path + "' is a folder; give a file name in it");
  }
  if (!extensions.empty())
  {
    const std::string extension = lowerExtension(path);
    if (std::find(extensions.begin(), extensions.end(), extension) == extensions.end())
    {
      std::string known;
      for (const std::string& e : extensions)
      {
        known += (known.empty() ? "" : ", ") + e;
      }
      throw UsageError(option + " '" + path + "': " +
        (extension.empty() ? std::string("no extension") : "unknown extension '" + extension + "'") + "; use " + known);
    }
  }
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty())
  {
    folder = ".";
  }
  if (!fs::exists(folder, ec))
  {
    throw UsageError(
      option + " '" + path + "': the folder '" + folder.string() + "' does not exist; create it first (mkdir -p)");
  }
  if (!fs::is_directory(folder, ec))
  {
    throw UsageError(option + " '" + path + "': '" + folder.string() + "' is not a folder");
  }
  if (::access(folder.c_str(), W_OK) != 0)
  {
    throw UsageError(option + " '" + path + "': the folder '" + folder.string() + "' is not writable");
  }
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
  {
    throw UsageError(option + " '" + path + "' exists and is not writable");
  }
}

bool keepsArrays(const std::string& path)
{
  const std::string extension = lowerExtension(path);
  return extension == ".vtp" || extension == ".vtk";
}

} // namespace cli
} // namespace lps
