#include "lpsBatchReport.h"

#include "lpsCsv.h"

#include <algorithm>
#include <cstdlib>
#include <iomanip>
#include <sstream>

namespace lps
{
namespace cli
{

const char* const SummaryHeader =
  "file,status,points,triangles,read_s,signature_s,context_s,segment_s,bestview_s,write_s,total_s,output_bytes,error\n";

std::string csvLine(const Row& row)
{
  std::ostringstream line;
  const auto count = [](const std::optional<long long>& n) { return n ? std::to_string(*n) : std::string(); };
  line << csvField(row.file) << "," << row.status << "," << count(row.points) << "," << count(row.triangles);
  line << std::fixed << std::setprecision(3);
  for (const std::string& stage : Stages)
  {
    line << ",";
    if (const auto it = row.seconds.find(stage); it != row.seconds.end())
    {
      line << it->second;
    }
  }
  line << "," << row.total << "," << count(row.outputBytes) << "," << csvField(row.error) << "\n";
  return line.str();
}

/// What lps prints on std::cerr while one mesh is computed (the helpers report there), kept for the summary's
/// error column and printed after the mesh's progress line so that it does not break the progress bar.
std::string joinedMessages(const std::vector<std::string>& lines)
{
  std::string joined;
  for (const std::string& line : lines)
  {
    std::string message = line;
    for (const std::string prefix : { "lps: error: ", "lps: " })
    {
      if (message.compare(0, prefix.size(), prefix) == 0)
      {
        message = message.substr(prefix.size());
        break;
      }
    }
    joined += (joined.empty() ? "" : "; ") + message;
  }
  return joined;
}

namespace
{
std::string reportLine(const std::string& key, const std::string& value)
{
  std::string line = key + " " + value;
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line + "\n";
}
} // namespace

std::string childReport(const Row& row, const std::vector<std::string>& messages)
{
  std::string report = reportLine("status", row.status) + reportLine("error", row.error);
  const std::pair<const char*, const std::optional<long long>*> counts[] = { { "points", &row.points },
    { "triangles", &row.triangles }, { "output_bytes", &row.outputBytes } };
  for (const auto& [key, count] : counts)
  {
    if (*count)
    {
      report += reportLine(key, std::to_string(**count));
    }
  }
  for (const auto& [stage, seconds] : row.seconds)
  {
    std::ostringstream value;
    value << stage << " " << std::setprecision(17) << seconds;
    report += reportLine("seconds", value.str());
  }
  for (const std::string& message : messages)
  {
    report += reportLine("message", message);
  }
  return report + "end\n";
}

bool readChildReport(const std::string& report, Row& row, std::vector<std::string>& messages, std::string& stage)
{
  std::istringstream lines(report);
  bool complete = false;
  for (std::string line; std::getline(lines, line);)
  {
    const std::size_t space = line.find(' ');
    const std::string key = line.substr(0, space);
    const std::string value = space == std::string::npos ? std::string() : line.substr(space + 1);
    if (key == "stage")
    {
      stage = value;
    }
    else if (key == "status")
    {
      row.status = value;
    }
    else if (key == "error")
    {
      row.error = value;
    }
    else if (key == "points" || key == "triangles" || key == "output_bytes")
    {
      (key == "points"         ? row.points
          : key == "triangles" ? row.triangles
                               : row.outputBytes) = std::strtoll(value.c_str(), nullptr, 10);
    }
    else if (key == "seconds")
    {
      std::istringstream pair(value);
      std::string name;
      double seconds = 0.0;
      pair >> name >> seconds;
      row.seconds[name] = seconds;
    }
    else if (key == "message")
    {
      messages.push_back(value);
    }
    else if (key == "end")
    {
      complete = true;
    }
  }
  return complete;
}

} // namespace cli
} // namespace lps
