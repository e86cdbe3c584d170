// The rows of lps batch's summary.csv, and the report a child process sends its parent about its mesh (lines
// "KEY VALUE", "end" last, so that a crash that cuts the report short is known for one).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace lps
{
namespace cli
{

/// The stages of a mesh, in the order summary.csv lists their seconds.
inline const std::vector<std::string> Stages = { "read", "signature", "context", "segment", "bestview", "write" };

/// One line of summary.csv.
struct Row
{
  std::string file;
  std::string status = "failed";
  std::optional<long long> points;
  std::optional<long long> triangles;
  std::map<std::string, double> seconds; ///< by stage; the stages that ran
  double total = 0.0;
  std::optional<long long> outputBytes;
  std::string error;
};

/// summary.csv's first line.
extern const char* const SummaryHeader;

/// One line of summary.csv.
std::string csvLine(const Row& row);

/// The messages of a failed mesh as one line: "lps: error: " dropped, "warning: " kept.
std::string joinedMessages(const std::vector<std::string>& lines);

/// A child process's row and messages as lines "KEY VALUE", "end" last: a report that a crash cuts short has none.
std::string childReport(const Row& row, const std::vector<std::string>& messages);

/// childReport() read back, and the last stage the child began ("stage NAME" lines); false without its "end".
bool readChildReport(const std::string& report, Row& row, std::vector<std::string>& messages, std::string& stage);

} // namespace cli
} // namespace lps
