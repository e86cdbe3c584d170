// Progress of long work on stderr: of one filter, from its own ProgressEvents (ProgressDisplay), and of lps batch
// over its meshes (BatchProgress); a bar redrawn in place on a terminal, plain lines otherwise.
#pragma once

#include "lpsBatchReport.h"
#include "lpsChildProcess.h"
#include "lpsRankBarrier.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/ioctl.h>
#include <unistd.h>

class vtkAlgorithm;

namespace lps
{
namespace cli
{

/// The bar both progress displays draw: "[####......]", filled by fraction in 0..1 of width.
std::string progressBar(double fraction, int width);

/// While alive, shows the algorithm's progress under `label` on stderr (unless progressShown() is off).
class ProgressDisplay
{
public:
  ProgressDisplay(vtkAlgorithm* algorithm, std::string label);
  ~ProgressDisplay();
  ProgressDisplay(const ProgressDisplay&) = delete;
  ProgressDisplay& operator=(const ProgressDisplay&) = delete;

  void show(double fraction);

  /// The seconds before anything is shown, so that shorter work stays silent: 1, or LPS_PROGRESS_DELAY when it
  /// holds a number ≥ 0 (0: progress from the start, for logs of short runs).
  static double quietSeconds();

private:
  using Clock = std::chrono::steady_clock;
  double elapsed() const;
  void draw(double fraction, double seconds);

  vtkAlgorithm* Algorithm = nullptr;
  unsigned long Tag = 0;
  std::string Label;
  bool Terminal = false;
  bool Shown = false;
  int LastTenth = -1;
  double LastDrawn = -1.0;
  Clock::time_point Start = Clock::now();
  double Quiet = quietSeconds();
  std::mutex Lock;
};

/// The name of an algorithm's work in messages: "signature" for vtkLaplacianPyramidSignature, and so on.
std::string workLabel(vtkAlgorithm* algorithm);

/// lps batch's progress on stderr: a bar with an ETA redrawn in place on a terminal, else one plain line per finished
/// mesh.
class BatchProgress
{
public:
  /// quiet (--quiet): no bar and no line for a mesh that is ok or skipped; failures are still reported.
  BatchProgress(std::ostream& terminal, int meshes, const Rank& rank, bool quiet)
    : Terminal(terminal)
    , IsTerminal(::isatty(STDERR_FILENO) == 1 && !quiet)
    , Quiet(quiet)
    , Meshes(meshes)
    , Prefix(rank.count > 1 ? "rank " + std::to_string(rank.index) + "/" + std::to_string(rank.count) + " " : "")
  {
  }

  /// Also writes each stage's name to fd as a line: a child process's parent then knows where it crashed.
  void reportStagesTo(int fd) { this->StageReport = fd; }

  void stage(const std::string& file, const std::string& stage)
  {
    if (this->StageReport >= 0)
    {
      writeAll(this->StageReport, "stage " + stage + "\n");
    }
    if (!this->IsTerminal)
    {
      return;
    }
    std::ostringstream bar;
    bar << "lps: batch: " << this->Prefix
        << progressBar(this->Meshes > 0 ? static_cast<double>(this->Finished) / this->Meshes : 1.0, 24) << " "
        << this->Finished << "/" << this->Meshes << " ETA " << this->eta() << "  " << file << ": " << stage;
    std::string line = bar.str();
    line.resize(std::min(line.size(), this->columns() - 1));
    this->Terminal << "\r\033[K" << line << std::flush;
  }

  void finished(const Row& row, const std::vector<std::string>& messages)
  {
    ++this->Finished;
    if (row.status == "ok")
    {
      ++this->Computed;
      this->ComputedSeconds += row.total;
    }
    if (this->Quiet && (row.status == "ok" || row.status == "skipped"))
    {
      return;
    }
    std::ostringstream line;
    line << "lps: batch: " << this->Prefix << "[" << this->Finished << "/" << this->Meshes << "] " << row.file << ": ";
    if (row.status == "ok")
    {
      line << "ok (" << std::fixed << std::setprecision(2) << row.total << " s)";
    }
    else if (row.status == "skipped")
    {
      line << "skipped (done)";
    }
    else
    {
      line << "failed: " << row.error;
    }
    this->Terminal << (this->IsTerminal ? "\r\033[K" : "") << line.str() << "\n";
    for (const std::string& message : messages)
    {
      this->Terminal << message << "\n";
    }
    this->Terminal << std::flush;
  }

  void done()
  {
    if (this->IsTerminal)
    {
      this->Terminal << "\r\033[K" << std::flush;
    }
  }

private:
  /// From the mean time of the meshes computed so far (skipped ones cost nothing).
  std::string eta() const
  {
    if (this->Computed == 0)
    {
      return "--:--";
    }
    const long seconds = static_cast<long>(this->ComputedSeconds / this->Computed * (this->Meshes - this->Finished));
    std::ostringstream text;
    text << seconds / 60 << ":" << std::setw(2) << std::setfill('0') << seconds % 60;
    return text.str();
  }

  std::size_t columns() const
  {
    winsize size{};
    return ::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 20 ? size.ws_col : 80;
  }

  std::ostream& Terminal;
  bool IsTerminal;
  bool Quiet = false;
  int Meshes;
  std::string Prefix;
  int Finished = 0;
  int Computed = 0;
  double ComputedSeconds = 0.0;
  int StageReport = -1;
};

} // namespace cli
} // namespace lps
