// What lps batch runs on each mesh: the steps (--steps), their filters set up once from the options under the
// steps' own names (so that a bad option fails before any mesh), the outputs' names, and the usage text.
#pragma once

#include "lpsArguments.h"

#include "vtkBestViewSelector.h"
#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace lps
{
namespace cli
{

/// A step's option as lps batch reads it (batchName) and as the step's own command does (stepName).
struct StepOption
{
  std::string batchName, stepName;
};
extern const std::vector<StepOption> ContextStepOptions, SegmentStepOptions, BestViewStepOptions;

/// lps batch's option table: its own options and each step's, from the step's command table under the batch's
/// names; the parser and --help read it.
const CommandSpec& batchCommand();

/// The steps --steps lists (signature always runs).
struct Steps
{
  bool context = false;
  bool segment = false;
  bool bestView = false;
};

/// "signature,context,...": throws UsageError on an unknown or empty list.
Steps parseSteps(const std::string& list);

/// The filters every mesh goes through, set up once from the options so that a bad option fails before any mesh.
struct Pipeline
{
  Steps steps;
  vtkSmartPointer<vtkLaplacianPyramidSignature> signature;
  Arguments contextOptions;
  vtkSmartPointer<vtkLabelSwopSegmentation> segmentation;
  vtkSmartPointer<vtkBestViewSelector> bestView;

  /// Every filter set from the options, each option checked (an error names it), chosen or not.
  Pipeline(const Arguments& args, const Steps& chosen);

  /// Every parameter that shapes the outputs, as one line of the .done record.
  std::string description() const;
};

/// The final names of a mesh's outputs in OUTPUT_DIR.
std::vector<std::string> outputNames(const std::string& stem, const Steps& steps);

} // namespace cli
} // namespace lps
