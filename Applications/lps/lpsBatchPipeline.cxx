#include "lpsBatchPipeline.h"

#include "lpsBestViewCommand.h"
#include "lpsCommands.h"
#include "lpsSteps.h"

#include "vtkContextSignature.h"

#include <iomanip>
#include <sstream>

namespace lps
{
namespace cli
{

namespace
{
/// The prose of lps batch --help around its options.
const char* const BatchSummary =
  "Runs the steps on every mesh of INPUT_DIR (.off .ply .obj .stl .vtk .vtp; not in subfolders; in name order) and "
  "writes into OUTPUT_DIR (created when missing), named after each file's stem.";
const char* const BatchNotes = R"notes(Outputs:
  STEM.vtp                  the mesh with every array the steps add (LPS, ContextLPS, SegmentId, ...)
  STEM.seg                  segment step: the segment of each face, in the file's face order
  STEM_bestview.png, .json  bestview step: the best view coloured by f; its camera and U
  summary.csv               one row per mesh: file, status (ok, skipped, failed, pending), points,
                            triangles, seconds of read, signature, context, segment, bestview, write and
                            in all, output bytes, error message

Steps (--steps, comma-separated; they run in this order; default signature,context):
  signature   the 3DLPS, point array LPS, as lps signature (computed for every mesh: the others use it)
  context     Context 3DLPS, point array ContextLPS, as lps context
  segment     label-swop segmentation, cell array SegmentId and the .seg file, as lps segment
  bestview    best-view selection, as lps bestview (renders: needs an X display, e.g. xvfb-run -a)

Options come from the steps' own commands, with their ranges and defaults; renamed where two steps share a
name (--segment-level, --segment-rings, --view-level). The signature is the robust one unless the bestview step
is chosen (it reads a level of the paper's) or --paper is given.

Resuming: each file is written as .NAME.tmp-PID beside NAME and renamed once complete, so a killed run
leaves no truncated file under a final name; the next run removes such temporaries. A finished mesh gets
OUTPUT_DIR/.lps-batch/STEM.done, written last: lps's version, the input's size and time, the steps and
every parameter.
A later run skips a mesh ("skipped (done)") whose record matches and whose outputs exist, and computes
the others again (failed ones included).

Ranks: under mpiexec -n N each process takes its rank and size from OMPI_COMM_WORLD_RANK and
OMPI_COMM_WORLD_SIZE, else PMI_RANK and PMI_SIZE, else 0 of 1 (no MPI library is linked), and computes
the meshes i (0-based, in name order) with i % N == rank. Each mesh's summary row is written to
.lps-batch/FILE.row. A rank that is done waits until every rank has computed its meshes (a flock on
.lps-batch/ranks.lock; launchers abort the whole job when one process exits non-zero), then rebuilds
summary.csv from the rows of all meshes and exits: 1 when one of its own meshes failed. Ranks run one
after another (setting those variables by hand) give the same files; until the last has run, the summary
lists the meshes of the others as "pending" (or with their row from an earlier run).

Each mesh is computed in a child process: one that crashes (a signal, or killed for memory) is reported
as failed, with the step it was in, and the others go on.

Progress on stderr: a bar with an ETA on a terminal, else one line per mesh. Exit 0 when every mesh is
ok or skipped, 1 when a mesh failed (the others are still computed), 2 for bad arguments.
)notes";

/// A step's options under the batch's names, from the step's own option table (its value and help), prefixed by
/// the step.
void addStepOptions(std::vector<OptionSpec>& options, const char* step, const CommandSpec& command,
  const std::vector<StepOption>& renames)
{
  for (const StepOption& rename : renames)
  {
    for (const OptionSpec& option : command.options)
    {
      if (option.name == rename.stepName)
      {
        const bool renamed = rename.batchName != rename.stepName;
        std::string help = option.help;
        const std::size_t required = help.find("(required)");
        if (required != std::string::npos)
        {
          help.replace(required, 10, "(required with this step)");
        }
        options.push_back({ rename.batchName, option.value,
          std::string(step) + ": " + help +
            (renamed ? " (" + std::string(step) + "'s " + rename.stepName + ")" : "") });
      }
    }
  }
}
} // namespace

const std::vector<StepOption> ContextStepOptions = { { "--rings", "--rings" } };
const std::vector<StepOption> SegmentStepOptions = { { "-n", "-n" }, { "--segments", "-n" },
  { "--segment-level", "--level" }, { "--robust-level", "--robust-level" }, { "--segment-rings", "--rings" },
  { "--density-sigma", "--density-sigma" }, { "--exemplars", "--exemplars" }, { "--merge", "--merge" },
  { "--crease-weight", "--crease-weight" }, { "--crease-factor", "--crease-factor" }, { "--short-cut", "--short-cut" },
  { "--limbs", "--limbs" }, { "--boundary-reach", "--boundary-reach" },
  { "--boundary-smoothness", "--boundary-smoothness" }, { "--islands", "--islands" } };
const std::vector<StepOption> BestViewStepOptions = { { "--function", "--function" }, { "--view-level", "--level" },
  { "--views", "--views" }, { "--size", "--size" }, { "--view-angle", "--view-angle" },
  { "--tolerance", "--tolerance" }, { "--exhaustive", "--exhaustive" }, { "--visibility", "--visibility" },
  { "--up", "--up" }, { "--viewpoints", "--viewpoints" } };

const CommandSpec& batchCommand()
{
  static const CommandSpec command = [] {
    std::vector<OptionSpec> options = { { "--output", "OUTPUT_DIR",
                                          "the output folder (required; created when missing)" },
      { "--steps", "LIST",
        "comma-separated, run in this order: signature (always: the others use it), context, segment, bestview "
        "(renders: needs an X display) (default signature,context)" } };
    for (const OptionSpec& option : SignatureOptionSpecs)
    {
      options.push_back({ option.name, option.value, "signature: " + option.help });
    }
    addStepOptions(options, "context", contextCommand(), ContextStepOptions);
    addStepOptions(options, "segment", segmentCommand(), SegmentStepOptions);
    addStepOptions(options, "bestview", bestViewCommand(), BestViewStepOptions);
    options.push_back(PrecisionOption);
    options.insert(options.end(), CommonOptionSpecs.begin(), CommonOptionSpecs.end());
    return CommandSpec{ "batch", "INPUT_DIR -o OUTPUT_DIR [--steps signature,context] [options]", BatchSummary, options,
      BatchNotes };
  }();
  return command;
}

Steps parseSteps(const std::string& list)
{
  Steps steps;
  std::stringstream items(list);
  std::string step;
  int count = 0;
  while (std::getline(items, step, ','))
  {
    if (step == "context")
    {
      steps.context = true;
    }
    else if (step == "segment")
    {
      steps.segment = true;
    }
    else if (step == "bestview")
    {
      steps.bestView = true;
    }
    else if (step != "signature")
    {
      throw UsageError("unknown step '" + step + "' in --steps; the steps are signature, context, segment, bestview");
    }
    ++count;
  }
  if (count == 0)
  {
    throw UsageError("--steps needs at least one of signature, context, segment, bestview");
  }
  return steps;
}

namespace
{
/// The options of one step under the names its own command reads: {batch name, step name} pairs.
Arguments stepOptions(const Arguments& batch, const std::vector<StepOption>& names)
{
  Arguments step;
  for (const StepOption& name : names)
  {
    if (const auto value = batch.get(name.batchName))
    {
      step.options[name.stepName] = *value;
    }
  }
  return step;
}
} // namespace

Pipeline::Pipeline(const Arguments& args, const Steps& chosen)
  : steps(chosen)
  , signature(signatureFilter(args))
{
  // Validated under the batch's names, before they are handed over under the steps' own names.
  for (const char* renamed : { "--segment-level", "--segment-rings", "--view-level" })
  {
    args.integer(renamed, 0);
  }
  // Always explicit: withContext keeps a ContextLPS the input already has unless --rings is given.
  this->contextOptions.options["--rings"] =
    std::to_string(args.integer("--rings", vtkContextSignature::DefaultNumberOfRings));
  if (robustAsked(args) && args.get("--segment-level"))
  {
    throw UsageError("--segment-level picks a level of the paper's signature: add --paper for it, or give "
                     "--robust-level for the robust signature (the default)");
  }
  // Every step's options are checked, chosen or not, so that a typo never waits for the step to be chosen.
  if (steps.segment && !args.get("-n") && !args.get("--segments"))
  {
    throw UsageError("the segment step needs -n SEGMENTS");
  }
  this->segmentation = segmentationFilter(stepOptions(args, SegmentStepOptions));
  args.choice("--function", { { "level", 0 }, { "ranksum", 1 } }, 0); // batch has no --array
  this->bestView = bestViewSelector(stepOptions(args, BestViewStepOptions));
}

std::string Pipeline::description() const
{
  std::ostringstream out;
  out << std::setprecision(17);
  vtkLaplacianPyramidSignature* s = this->signature;
  out << "signature(levels=" << s->GetNumberOfLevels() << " sigma-factor=" << s->GetSigmaFactor()
      << " sigma=" << s->GetSigma() << " normalize=" << s->GetScaleNormalization()
      << " gaussian=" << s->GetGaussianWeights() << " laplacian=" << s->GetLaplacianWeights()
      << (s->GetRobust() ? " robust=1 robust-levels=" + std::to_string(s->GetRobustNumberOfLevels()) : "") << ")";
  if (this->steps.context)
  {
    out << " context(rings=" << *this->contextOptions.get("--rings") << ")";
  }
  if (this->steps.segment)
  {
    vtkLabelSwopSegmentation* g = this->segmentation;
    out << " segment(n=" << g->GetNumberOfSegments() << " level=" << g->GetLevel()
        << " robust-level=" << g->GetRobustLevel() << " rings=" << g->GetNumberOfRings()
        << " density-sigma=" << g->GetSigma() << " exemplars=" << g->GetExemplarMode()
        << " merge=" << g->GetMergeCriterion() << " crease-weight=" << g->GetCreaseWeight()
        << " crease-factor=" << g->GetCreaseFactor() << " short-cut=" << g->GetShortCutExponent()
        << " limbs=" << g->GetMaximumLimbs() << " boundary-reach=" << g->GetBoundaryReach()
        << " boundary-smoothness=" << g->GetBoundarySmoothness() << " islands=" << g->GetConnectSegments() << ")";
  }
  if (this->steps.bestView)
  {
    vtkBestViewSelector* b = this->bestView;
    out << " bestview(function=" << b->GetViewFunction() << " level=" << b->GetLevel()
        << " views=" << b->GetNumberOfCandidateViews() << " exhaustive=" << b->GetExhaustive()
        << " size=" << b->GetImageSize() << " view-angle=" << b->GetViewAngle()
        << " tolerance=" << b->GetSearchTolerance() << " visibility=" << b->GetVisibility()
        << " up-mode=" << b->GetUpMode() << " up=" << b->GetReferenceUp()[0] << "," << b->GetReferenceUp()[1] << ","
        << b->GetReferenceUp()[2] << " viewpoints=" << (b->GetViewsFromAbove() ? "above" : "all") << ")";
  }
  return out.str();
}

std::vector<std::string> outputNames(const std::string& stem, const Steps& steps)
{
  std::vector<std::string> names = { stem + ".vtp" };
  if (steps.segment)
  {
    names.push_back(stem + ".seg");
  }
  if (steps.bestView)
  {
    names.push_back(stem + "_bestview.png");
    names.push_back(stem + "_bestview.json");
  }
  return names;
}

} // namespace cli
} // namespace lps
