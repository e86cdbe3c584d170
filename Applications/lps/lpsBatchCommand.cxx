// lps batch INPUT_DIR -o OUTPUT_DIR [--steps signature,context,segment,bestview] [step options]
//
// Every mesh of INPUT_DIR goes through the filters of lps signature, context, segment and bestview, set up by the
// same helpers (lpsArguments.h, lpsSteps.h, lpsBestViewCommand.h). What makes a long collection safe to run:
// - every file is written under a temporary name beside its final one and renamed once complete (atomic on
//   POSIX), so a killed run leaves complete files or temporaries, never a truncated file under a final name;
// - a record per mesh, written last, says which input and parameters its outputs came from, so a rerun skips it;
// - ranks of mpiexec (read from the environment, no MPI library) split the meshes by index; each mesh's summary
//   row is a file of its own; a rank waits on a file lock until every rank has computed its meshes, then
//   rebuilds summary.csv from the rows and exits (RankBarrier);
// - each mesh is computed in a child process, so that a reader or filter that crashes (or the kernel killing it
//   for memory) fails that mesh only: the child sends its summary row back through a pipe.
#include "lpsBatchCommand.h"
#include "vtkContextSignature.h"

#include "lpsArguments.h"
#include "lpsBatchFiles.h"
#include "lpsBestViewCommand.h"
#include "lpsChildProcess.h"
#include "lpsCsv.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsRankBarrier.h"
#include "lpsRender.h"
#include "lpsSteps.h"

#include <vtkCellArray.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef __linux__
#include <sys/prctl.h>
#endif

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

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const RecordFolder = ".lps-batch";
const std::vector<std::string> MeshExtensions = { ".off", ".ply", ".obj", ".stl", ".vtk", ".vtp" };
/// The timed stages, in the order of the summary's columns.
const std::vector<std::string> Stages = { "read", "signature", "context", "segment", "bestview", "write" };

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Steps
{
  bool context = false;
  bool segment = false;
  bool bestView = false;
};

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

/// The filters every mesh goes through, set up once from the options so that a bad option fails before any mesh.
struct Pipeline
{
  Steps steps;
  vtkSmartPointer<vtkLaplacianPyramidSignature> signature;
  Arguments contextOptions;
  vtkSmartPointer<vtkLabelSwopSegmentation> segmentation;
  vtkSmartPointer<vtkBestViewSelector> bestView;

  Pipeline(const Arguments& args, const Steps& chosen)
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
      { { "-n", "-n" }, { "--segments", "-n" }, { "--segment-level", "--level" },
        { "--robust-level", "--robust-level" }, { "--segment-rings", "--rings" },
        { "--density-sigma", "--density-sigma" }, { "--exemplars", "--exemplars" }, { "--merge", "--merge" },
        { "--crease-weight", "--crease-weight" }, { "--short-cut", "--short-cut" },
        { "--boundary-reach", "--boundary-reach" }, { "--boundary-smoothness", "--boundary-smoothness" },
        { "--islands", "--islands" } }));
    args.choice("--function", { { "level", 0 }, { "ranksum", 1 } }, 0); // batch has no --array
    this->bestView = bestViewSelector(stepOptions(args,
      { { "--function", "--function" }, { "--view-level", "--level" }, { "--views", "--views" }, { "--size", "--size" },
        { "--view-angle", "--view-angle" }, { "--tolerance", "--tolerance" }, { "--exhaustive", "--exhaustive" },
        { "--visibility", "--visibility" }, { "--up", "--up" }, { "--viewpoints", "--viewpoints" } }));
  }

  /// Every parameter that shapes the outputs, as one line of the .done record.
  std::string description() const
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
};

struct MeshFile
{
  fs::path path;
  std::string name;        ///< the file name, the summary's key
  std::string stem;        ///< the outputs' names
  std::string stemTakenBy; ///< an earlier file of the same stem, whose outputs this one would overwrite
};

std::vector<MeshFile> listMeshes(const fs::path& folder)
{
  std::vector<MeshFile> meshes;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
  {
    const std::string extension = lowerExtension(entry.path().string());
    std::error_code ec;
    if (entry.is_regular_file(ec) &&
      std::find(MeshExtensions.begin(), MeshExtensions.end(), extension) != MeshExtensions.end())
    {
      meshes.push_back({ entry.path(), entry.path().filename().string(), entry.path().stem().string(), "" });
    }
  }
  std::sort(meshes.begin(), meshes.end(), [](const MeshFile& a, const MeshFile& b) { return a.name < b.name; });
  std::map<std::string, std::string> firstOfStem;
  for (MeshFile& mesh : meshes)
  {
    const auto [it, isFirst] = firstOfStem.emplace(mesh.stem, mesh.name);
    if (!isFirst)
    {
      mesh.stemTakenBy = it->second;
    }
  }
  return meshes;
}

/// The final names of a mesh's outputs in OUTPUT_DIR.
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

/// The triangles the filters see: each polygon of k corners is fanned into k - 2.
long long countTriangles(vtkPolyData* mesh)
{
  vtkCellArray* polys = mesh->GetPolys();
  return polys->GetNumberOfConnectivityIds() - 2 * polys->GetNumberOfCells();
}

/// The record's lines that must match for the outputs to count as done: format, input and parameters.
std::string recordKey(const MeshFile& mesh, const Pipeline& pipeline)
{
  std::error_code ec;
  const auto size = fs::file_size(mesh.path, ec);
  const auto time = fs::last_write_time(mesh.path, ec).time_since_epoch().count();
  std::ostringstream key;
  key << "lps batch record 1\nversion " << LPS_VERSION << "\ninput " << mesh.name << " " << size << " " << time
      << "\nsteps " << pipeline.description() << " precision=" << (singlePrecisionOutput() ? "single" : "double")
      << "\n";
  return key.str();
}

/// What lps prints on std::cerr while one mesh is computed (the helpers report there), kept for the summary's
/// error column and printed after the mesh's progress line so that it does not break the progress bar.
/// The messages of a failed mesh as one line: "lps: error: " dropped, "warning: " kept.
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

std::string reportLine(const std::string& key, const std::string& value)
{
  std::string line = key + " " + value;
  std::replace(line.begin(), line.end(), '\n', ' ');
  return line + "\n";
}

/// A child process's row and messages as lines "KEY VALUE", "end" last: a report that a crash cuts short has none.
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

/// childReport() read back, and the last stage the child began ("stage NAME" lines); false without its "end".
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

/// Progress on stderr: a bar with an ETA redrawn in place on a terminal, else one plain line per finished mesh.
class Progress
{
public:
  /// quiet (--quiet): no bar and no line for a mesh that is ok or skipped; failures are still reported.
  Progress(std::ostream& terminal, int meshes, const Rank& rank, bool quiet)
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
    const int width = 24;
    const int filled = this->Meshes > 0 ? width * this->Finished / this->Meshes : width;
    std::ostringstream bar;
    bar << "lps: batch: " << this->Prefix << "[" << std::string(filled, '#') << std::string(width - filled, '.') << "] "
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

class Batch
{
public:
  Batch(fs::path output, Pipeline& pipeline)
    : Output(std::move(output))
    , Records(this->Output / RecordFolder)
    , Filters(pipeline)
  {
  }

  /// Removes what killed runs left of this mesh's files (only the rank that owns the mesh touches them).
  void removeLeftTemporaries(const MeshFile& mesh, const std::multimap<std::string, fs::path>& left) const
  {
    std::vector<fs::path> finals = { this->Records / (mesh.stem + ".done"), this->Records / (mesh.name + ".row") };
    for (const std::string& name : outputNames(mesh.stem, { true, true, true }))
    {
      finals.push_back(this->Output / name);
    }
    for (const fs::path& final : finals)
    {
      const auto [first, last] = left.equal_range(final.string());
      for (auto it = first; it != last; ++it)
      {
        std::error_code ec;
        fs::remove(it->second, ec);
      }
    }
  }

  Row process(const MeshFile& mesh, Progress& progress, std::vector<std::string>& messages)
  {
    const auto start = Clock::now();
    Row row;
    row.file = mesh.name;
    if (!mesh.stemTakenBy.empty())
    {
      row.error = "its outputs would overwrite those of '" + mesh.stemTakenBy + "' (the same name stem)";
      return row;
    }
    const std::vector<std::string> outputs = outputNames(mesh.stem, this->Filters.steps);
    const fs::path record = this->Records / (mesh.stem + ".done");
    const std::string key = recordKey(mesh, this->Filters);
    if (this->skip(record, key, outputs, row))
    {
      row.total = secondsSince(start);
      return row;
    }
    std::error_code ec;
    fs::remove(record, ec); // the outputs are about to be replaced: no record may vouch for them meanwhile
    this->computeInChild(mesh, progress, outputs, key, row, messages);
    row.total = secondsSince(start);
    return row;
  }

  bool writeRow(const MeshFile& mesh, const Row& row) const
  {
    return writeTextFileAtomically(this->Records, mesh.name + ".row", csvLine(row));
  }

  /// summary.csv from the rows of every mesh (the caller holds the RankBarrier, so no other rank writes it now).
  bool writeSummary(const std::vector<MeshFile>& meshes) const
  {
    std::string table = SummaryHeader;
    for (const MeshFile& mesh : meshes)
    {
      const std::optional<std::string> row = readTextFile(this->Records / (mesh.name + ".row"));
      table += row ? *row : csvField(mesh.name) + ",pending,,,,,,,,,,,\n";
    }
    return writeTextFileAtomically(this->Output, "summary.csv", table);
  }

private:
  /// compute(), with what it prints kept: the error of a failed mesh, the warnings of one that is ok.
  void computeCapturing(const MeshFile& mesh, Progress& progress, const std::vector<std::string>& outputs,
    const std::string& key, Row& row, std::vector<std::string>& messages)
  {
    StderrCapture capture;
    const bool ok = this->compute(mesh, progress, outputs, key, row);
    const std::vector<std::string> lines = capture.lines();
    if (ok)
    {
      row.status = "ok";
      messages = lines; // warnings
    }
    else
    {
      row.error = lines.empty() ? "failed" : joinedMessages(lines);
    }
  }

  /// computeCapturing() in a child process. The parent computes nothing itself (no SMP threads, no X
  /// connection), so the fork copies no thread or display state; it reads the child's report until the child
  /// exits, and a child that dies without a complete report makes the mesh fail with its signal and step.
  void computeInChild(const MeshFile& mesh, Progress& progress, const std::vector<std::string>& outputs,
    const std::string& key, Row& row, std::vector<std::string>& messages)
  {
    int channel[2] = { -1, -1 };
    std::cout.flush();
    std::cerr.flush();
    const pid_t parent = ::getpid();
    const pid_t child = ::pipe(channel) == 0 ? ::fork() : -1;
    if (child < 0)
    {
      for (const int fd : channel)
      {
        if (fd >= 0)
        {
          ::close(fd);
        }
      }
      this->computeCapturing(mesh, progress, outputs, key, row, messages); // no process to spare: here
      return;
    }
    if (child == 0)
    {
      ::close(channel[0]);
#ifdef __linux__
      ::prctl(PR_SET_PDEATHSIG, SIGKILL); // a killed batch (SIGKILL, mpiexec's abort) takes its mesh with it
#endif
      if (::getppid() != parent)
      {
        ::_exit(EXIT_FAILURE); // the parent died before prctl took effect
      }
      progress.reportStagesTo(channel[1]);
      std::vector<std::string> childMessages;
      try
      {
        this->computeCapturing(mesh, progress, outputs, key, row, childMessages);
      }
      catch (const std::exception& e)
      {
        row.status = "failed";
        row.error = e.what();
      }
      writeAll(channel[1], childReport(row, childMessages));
      std::cout.flush();
      std::fflush(nullptr);  // _exit() flushes nothing, and the child's stdio buffers are its own
      ::_exit(EXIT_SUCCESS); // not exit(): the parent's objects are the parent's to destroy
    }
    ::close(channel[1]);
    const std::string report = readAll(channel[0]);
    ::close(channel[0]);
    int status = 0;
    while (::waitpid(child, &status, 0) < 0 && errno == EINTR)
    {
    }
    std::string stage = "read";
    if (!readChildReport(report, row, messages, stage) || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
      row.status = "failed";
      row.error = WIFSIGNALED(status) ? "crashed in the " + stage + " step (signal " +
          std::to_string(WTERMSIG(status)) + ", " + ::strsignal(WTERMSIG(status)) + ")"
                                      : "the process computing it ended in the " + stage + " step without a result";
      this->removeTemporariesOf(child);
    }
  }

  /// What a crashed child left under temporary names (the next run would remove them too).
  void removeTemporariesOf(pid_t child) const
  {
    const std::string suffix = ".tmp-" + std::to_string(child);
    for (const fs::path& folder : { this->Output, this->Records })
    {
      std::error_code ec;
      for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      {
        const std::string name = it->path().filename().string();
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
        {
          std::error_code removeError;
          fs::remove(it->path(), removeError);
        }
      }
    }
  }

  /// True, with the row filled in, when the record matches and every output exists.
  bool skip(const fs::path& record, const std::string& key, const std::vector<std::string>& outputs, Row& row) const
  {
    const std::optional<std::string> text = readTextFile(record);
    if (!text || text->compare(0, key.size(), key) != 0)
    {
      return false;
    }
    long long bytes = 0;
    for (const std::string& name : outputs)
    {
      std::error_code ec;
      const auto size = fs::file_size(this->Output / name, ec);
      if (ec)
      {
        return false;
      }
      bytes += static_cast<long long>(size);
    }
    std::istringstream counts(text->substr(key.size()));
    long long points = 0;
    long long triangles = 0;
    std::string word;
    counts >> word >> points >> word >> triangles;
    row.status = "skipped";
    row.points = points;
    row.triangles = triangles;
    row.outputBytes = bytes;
    return true;
  }

  /// The steps on one mesh; false on the first failure (the reason is on std::cerr).
  bool compute(
    const MeshFile& mesh, Progress& progress, const std::vector<std::string>& outputs, const std::string& key, Row& row)
  {
    const std::string path = mesh.path.string();
    auto last = Clock::now();
    const auto stageDone = [&](const std::string& stage) {
      row.seconds[stage] = secondsSince(last);
      last = Clock::now();
    };
    Pipeline& pipeline = this->Filters;

    progress.stage(mesh.name, "read");
    vtkSmartPointer<vtkPolyData> current = readMesh(path);
    if (!current)
    {
      return false;
    }
    row.points = current->GetNumberOfPoints();
    row.triangles = countTriangles(current);
    stageDone("read");

    progress.stage(mesh.name, "signature");
    pipeline.signature->SetInputData(current);
    if (!updateToNonEmptyOutput(pipeline.signature, std::string("the signature of '") + path + "'"))
    {
      return false;
    }
    current = pipeline.signature->GetOutput();
    stageDone("signature");

    if (pipeline.steps.context)
    {
      progress.stage(mesh.name, "context");
      if (!(current = withContext(current, pipeline.contextOptions, path)))
      {
        return false;
      }
      stageDone("context");
    }
    if (pipeline.steps.segment)
    {
      progress.stage(mesh.name, "segment");
      pipeline.segmentation->SetInputData(current);
      if (!updateToNonEmptyOutput(pipeline.segmentation, std::string("the segmentation of '") + path + "'"))
      {
        return false;
      }
      current = pipeline.segmentation->GetOutput();
      stageDone("segment");
    }
    PendingFiles files(this->Output);
    if (pipeline.steps.bestView)
    {
      progress.stage(mesh.name, "bestview");
      pipeline.bestView->SetInputData(current);
      if (!updateToNonEmptyOutput(pipeline.bestView, std::string("best-view selection on '") + path + "'"))
      {
        return false;
      }
      current = pipeline.bestView->GetOutput(0);
      if (!renderBestView(pipeline.bestView, files.add(mesh.stem + "_bestview.png")))
      {
        return false;
      }
      stageDone("bestview");
    }

    progress.stage(mesh.name, "write");
    if (!writePolyData(current, files.add(mesh.stem + ".vtp"), ".vtp") ||
      (pipeline.steps.segment && !writeSegmentFile(current, files.add(mesh.stem + ".seg"))) ||
      (pipeline.steps.bestView &&
        !writeTextFile(files.add(mesh.stem + "_bestview.json"), bestViewJson(pipeline.bestView))))
    {
      return false;
    }
    std::string error;
    if (!files.commit(error))
    {
      std::cerr << "lps: error: " << error << "\n";
      return false;
    }
    long long bytes = 0;
    for (const std::string& name : outputs)
    {
      std::error_code ec;
      bytes += static_cast<long long>(fs::file_size(this->Output / name, ec));
    }
    row.outputBytes = bytes;
    // Last: only now do the outputs count as done.
    if (!writeTextFileAtomically(this->Records, mesh.stem + ".done",
          key + "points " + std::to_string(*row.points) + "\ntriangles " + std::to_string(*row.triangles) + "\n"))
    {
      return false;
    }
    stageDone("write");
    return true;
  }

  fs::path Output;
  fs::path Records;
  Pipeline& Filters;
};

} // namespace

namespace
{
/// The signature options that take a value (all but the --robust and --paper flags).
std::vector<std::string> valuedSignatureOptions()
{
  std::vector<std::string> valued;
  for (const OptionSpec& option : SignatureOptionSpecs)
  {
    if (!option.value.empty())
    {
      valued.push_back(option.name);
    }
  }
  return valued;
}
} // namespace

int runBatch(int argc, char** argv)
{
  for (int i = 2; i < argc; ++i)
  {
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h")
    {
      std::cout << BatchUsage;
      return EXIT_SUCCESS;
    }
  }
  const Arguments args(argc, argv, 2,
    with({ "--output", "--steps", "--rings", "-n", "--segments", "--segment-level", "--segment-rings",
           "--density-sigma", "--exemplars", "--merge", "--robust-level", "--crease-weight", "--short-cut",
           "--boundary-reach", "--boundary-smoothness", "--islands", "--function", "--view-level", "--views", "--size",
           "--view-angle", "--tolerance", "--visibility", "--up", "--viewpoints", "--threads", "--precision" },
      valuedSignatureOptions()),
    { "--exhaustive", "--robust", "--paper", "--quiet" });
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("batch needs one input folder and -o OUTPUT_DIR");
  }
  const fs::path input = args.positional[0];
  const fs::path output = *args.get("--output");
  std::error_code ec;
  if (!fs::is_directory(input, ec))
  {
    throw UsageError("'" + input.string() + "' " + (fs::exists(input, ec) ? "is not a directory" : "does not exist"));
  }
  if (fs::exists(output, ec) && fs::equivalent(input, output, ec))
  {
    throw UsageError("OUTPUT_DIR must differ from INPUT_DIR (the outputs are meshes too)");
  }
  const Steps steps = parseSteps(args.get("--steps").value_or("signature,context"));
  // The best view reads one level of the paper's signature (as lps bestview): with that step, the paper's mode.
  robustByDefault() = !steps.bestView;
  Pipeline pipeline(args, steps);
  if (pipeline.steps.bestView)
  {
    requireDisplay("the bestview step");
  }
  setUpThreads(args);
  progressShown() = false; // the batch's own progress below; the steps' progress would break its bar
  const Rank rank = rankFromEnvironment();

  fs::create_directories(output / RecordFolder, ec);
  if (ec)
  {
    throw std::runtime_error("cannot create '" + (output / RecordFolder).string() + "': " + ec.message());
  }
  std::ostream terminal(std::cerr.rdbuf());                   // std::cerr itself is captured while a mesh is computed
  RankBarrier barrier(output / RecordFolder, rank, terminal); // first, so that no rank can finish before it
  const std::vector<MeshFile> meshes = listMeshes(input);
  std::multimap<std::string, fs::path> left = leftTemporaries(output);
  left.merge(leftTemporaries(output / RecordFolder));

  std::vector<const MeshFile*> mine;
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    if (static_cast<int>(i % rank.count) == rank.index)
    {
      mine.push_back(&meshes[i]);
    }
  }
  Progress progress(terminal, static_cast<int>(mine.size()), rank, args.flag("--quiet"));
  Batch batch(output, pipeline);
  const auto start = Clock::now();
  std::map<std::string, int> counts;
  for (const MeshFile* mesh : mine)
  {
    batch.removeLeftTemporaries(*mesh, left);
    std::vector<std::string> messages;
    Row row = batch.process(*mesh, progress, messages);
    if (!batch.writeRow(*mesh, row))
    {
      row.status = "failed";
    }
    ++counts[row.status];
    progress.finished(row, messages);
  }
  progress.done();
  barrier.waitForAllRanks();
  // Only the holder of the barrier writes summary.csv, so a temporary of it from before our start is a killed run's.
  const auto [firstLeft, lastLeft] = left.equal_range((output / "summary.csv").string());
  for (auto it = firstLeft; it != lastLeft; ++it)
  {
    fs::remove(it->second, ec);
  }
  const bool summaryWritten = batch.writeSummary(meshes);
  std::cout << "batch: " << counts["ok"] << " ok, " << counts["skipped"] << " skipped, " << counts["failed"]
            << " failed of " << mine.size() << " meshes";
  if (rank.count > 1)
  {
    std::cout << " (rank " << rank.index << " of " << rank.count << ", " << meshes.size() << " meshes in all)";
  }
  std::cout << " in " << std::fixed << std::setprecision(1) << secondsSince(start) << " s; summary "
            << (output / "summary.csv").string() << "\n";
  return counts["failed"] == 0 && summaryWritten ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace cli
} // namespace lps
