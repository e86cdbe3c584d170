#include "lpsProgress.h"

#include "lpsArguments.h"

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>

#include <unistd.h>

namespace lps
{
namespace cli
{
namespace
{
void onProgress(vtkObject*, unsigned long, void* clientData, void* callData)
{
  static_cast<ProgressDisplay*>(clientData)->show(callData ? *static_cast<double*>(callData) : 0.0);
}

std::string clock(double seconds)
{
  char text[32];
  if (seconds < 60.0)
  {
    std::snprintf(text, sizeof(text), "%.1f s", seconds);
  }
  else
  {
    std::snprintf(
      text, sizeof(text), "%d min %02d s", static_cast<int>(seconds / 60.0), static_cast<int>(seconds) % 60);
  }
  return text;
}
} // namespace

std::string workLabel(vtkAlgorithm* algorithm)
{
  static const std::map<std::string, std::string> labels = { { "vtkLaplacianPyramidSignature", "signature" },
    { "vtkContextSignature", "context" }, { "vtkLabelSwopSegmentation", "segmentation" },
    { "vtkBestViewSelector", "best view" }, { "vtkSignatureMatcher", "matching" }, { "vtkHeatKernelSignature", "hks" },
    { "vtkWaveKernelSignature", "wks" } };
  const auto it = labels.find(algorithm->GetClassName());
  return it != labels.end() ? it->second : "reading";
}

double ProgressDisplay::quietSeconds()
{
  const char* text = std::getenv("LPS_PROGRESS_DELAY");
  if (text && *text)
  {
    char* end = nullptr;
    const double seconds = std::strtod(text, &end);
    if (end && *end == '\0' && seconds >= 0.0 && std::isfinite(seconds))
    {
      return seconds;
    }
  }
  return 1.0;
}

ProgressDisplay::ProgressDisplay(vtkAlgorithm* algorithm, std::string label)
  : Label(std::move(label))
  , Terminal(::isatty(STDERR_FILENO) != 0)
{
  if (!progressShown())
  {
    return;
  }
  auto callback = vtkSmartPointer<vtkCallbackCommand>::New();
  callback->SetCallback(onProgress);
  callback->SetClientData(this);
  this->Algorithm = algorithm;
  this->Tag = algorithm->AddObserver(vtkCommand::ProgressEvent, callback);
}

ProgressDisplay::~ProgressDisplay()
{
  if (this->Algorithm)
  {
    this->Algorithm->RemoveObserver(this->Tag);
  }
  if (this->Shown)
  {
    const double seconds = this->elapsed();
    if (this->Terminal)
    {
      this->draw(1.0, seconds);
      std::cerr << "\n";
    }
    else
    {
      std::cerr << "lps: " << this->Label << " done in " << clock(seconds) << "\n";
    }
    std::cerr.flush();
  }
}

double ProgressDisplay::elapsed() const
{
  return std::chrono::duration<double>(Clock::now() - this->Start).count();
}

void ProgressDisplay::show(double fraction)
{
  const std::lock_guard<std::mutex> guard(this->Lock);
  const double seconds = this->elapsed();
  if (seconds < this->Quiet)
  {
    return;
  }
  fraction = std::min(1.0, std::max(0.0, fraction));
  if (this->Terminal)
  {
    if (seconds - this->LastDrawn >= 0.1) // ten redraws a second are plenty
    {
      this->draw(fraction, seconds);
    }
    return;
  }
  const int tenth = static_cast<int>(fraction * 10.0);
  if (tenth != this->LastTenth)
  {
    this->LastTenth = tenth;
    this->draw(fraction, seconds);
  }
}

std::string progressBar(double fraction, int width)
{
  const int filled = std::max(0, std::min(width, static_cast<int>(fraction * width)));
  return "[" + std::string(filled, '#') + std::string(width - filled, '.') + "]";
}

void ProgressDisplay::draw(double fraction, double seconds)
{
  this->Shown = true;
  this->LastDrawn = seconds;
  const int percent = static_cast<int>(fraction * 100.0);
  std::string eta;
  if (fraction > 0.02 && fraction < 1.0)
  {
    eta = ", about " + clock(seconds * (1.0 - fraction) / fraction) + " left";
  }
  if (this->Terminal)
  {
    std::cerr << "\rlps: " << this->Label << " " << progressBar(fraction, 30) << " " << percent << "% "
              << clock(seconds) << eta << "      ";
  }
  else
  {
    std::cerr << "lps: " << this->Label << " " << percent << "% after " << clock(seconds) << eta << "\n";
  }
  std::cerr.flush();
}

} // namespace cli
} // namespace lps
