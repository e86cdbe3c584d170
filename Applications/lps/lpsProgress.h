// Progress of long work on stderr, from the filters' own ProgressEvents: a bar redrawn in place on a terminal,
// plain lines otherwise; nothing for work that ends within a second.
#pragma once

#include <chrono>
#include <mutex>
#include <string>

class vtkAlgorithm;

namespace lps
{
namespace cli
{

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

} // namespace cli
} // namespace lps
