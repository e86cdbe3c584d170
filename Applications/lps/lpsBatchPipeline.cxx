#include "lpsBatchPipeline.h"

#include "lpsBestViewCommand.h"
#include "lpsSteps.h"

#include "vtkContextSignature.h"

#include <iomanip>
#include <sstream>

namespace lps
{
namespace cli
{

const char* const BatchUsage = R"usage(usage: lps batch INPUT_DIR -o OUTPUT_DIR [--steps signature,context] [options]

Runs the steps on every mesh of INPUT_DIR (.off .ply .obj .stl .vtk .vtp; not in subfolders; in name order)
and writes into OUTPUT_DIR (created when missing), named after each file's stem:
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

Options (the commands' own names and defaults; renamed where two steps share a name):
  signature   --levels 30  --sigma-factor 1.0  --sigma S  --normalize none|edge|area
              --gaussian fixed|updated  --laplacian updated|fixed (these with --paper)
              --robust (the default without the bestview step) | --paper (the default with it)
  context     --rings 10
  segment     -n N | --segments N (required with this step)  --segment-level 7 (segment's --level)
              --robust-level 4
              --segment-rings 3 (segment's --rings)  --density-sigma S  --exemplars minima|maxima
              --merge ward|boundary  --crease-weight 6  --short-cut 2  --boundary-reach 0.16
              --boundary-smoothness 2  --islands absorb|keep
  bestview    --function level|ranksum  --view-level 1 (bestview's --level)  --views 42  --size 512
              --view-angle 30  --tolerance 0.5  --exhaustive  --visibility auto|id-buffer|ray-cast
              --up auto|x|y|z|-x|-y|-z|none  --viewpoints above|all
  --precision single|double   the signature arrays of STEM.vtp in single (default: half the file) or
              double precision
  --threads N threads of each process (default: all cores, one under mpiexec with several ranks)
  --quiet     no progress bar and no line for a mesh that is ok or skipped (failures still show)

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
)usage";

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
Arguments stepOptions(const Arguments& batch, const std::vector<std::pair<std::string, std::string>>& names)
{
  Arguments step;
  for (const auto& [batchName, stepName] : names)
  {
    if (const auto value = batch.get(batchName))
    {
      step.options[stepName] = *value;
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
  this->segmentation = segmentationFilter(stepOptions(args,
    { { "-n", "-n" }, { "--segments", "-n" }, { "--segment-level", "--level" }, { "--robust-level", "--robust-level" },
      { "--segment-rings", "--rings" }, { "--density-sigma", "--density-sigma" }, { "--exemplars", "--exemplars" },
      { "--merge", "--merge" }, { "--crease-weight", "--crease-weight" }, { "--short-cut", "--short-cut" },
      { "--boundary-reach", "--boundary-reach" }, { "--boundary-smoothness", "--boundary-smoothness" },
      { "--islands", "--islands" } }));
  args.choice("--function", { { "level", 0 }, { "ranksum", 1 } }, 0); // batch has no --array
  this->bestView = bestViewSelector(stepOptions(args,
    { { "--function", "--function" }, { "--view-level", "--level" }, { "--views", "--views" }, { "--size", "--size" },
      { "--view-angle", "--view-angle" }, { "--tolerance", "--tolerance" }, { "--exhaustive", "--exhaustive" },
      { "--visibility", "--visibility" }, { "--up", "--up" }, { "--viewpoints", "--viewpoints" } }));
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
        << " short-cut=" << g->GetShortCutExponent() << " boundary-reach=" << g->GetBoundaryReach()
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
