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
#include "lpsBatchPipeline.h"
#include "lpsBatchReport.h"
#include "lpsBestViewCommand.h"
#include "lpsChildProcess.h"
#include "lpsCsv.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsProgress.h"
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

namespace
{
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const char* const RecordFolder = ".lps-batch";
const std::vector<std::string> MeshExtensions = { ".off", ".ply", ".obj", ".stl", ".vtk", ".vtp" };

double secondsSince(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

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

  Row process(const MeshFile& mesh, BatchProgress& progress, std::vector<std::string>& messages)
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
  void computeCapturing(const MeshFile& mesh, BatchProgress& progress, const std::vector<std::string>& outputs,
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
  void computeInChild(const MeshFile& mesh, BatchProgress& progress, const std::vector<std::string>& outputs,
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

  /// The mesh's outputs under temporary names, put in place together, then the .done record last: only then do
  /// the outputs count as done.
  bool writeOutputs(const MeshFile& mesh, vtkPolyData* current, PendingFiles& files,
    const std::vector<std::string>& outputs, const std::string& key, Row& row)
  {
    const Pipeline& pipeline = this->Filters;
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
    if (!writeTextFileAtomically(this->Records, mesh.stem + ".done",
          key + "points " + std::to_string(*row.points) + "\ntriangles " + std::to_string(*row.triangles) + "\n"))
    {
      return false;
    }
    return true;
  }

  /// The steps on one mesh; false on the first failure (the reason is on std::cerr).
  bool compute(const MeshFile& mesh, BatchProgress& progress, const std::vector<std::string>& outputs,
    const std::string& key, Row& row)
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
    if (!this->writeOutputs(mesh, current, files, outputs, key, row))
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
/// INPUT_DIR a folder, OUTPUT_DIR another one (the outputs are meshes too).
void checkFolders(const fs::path& input, const fs::path& output)
{
  std::error_code ec;
  if (!fs::is_directory(input, ec))
  {
    throw UsageError("'" + input.string() + "' " + (fs::exists(input, ec) ? "is not a directory" : "does not exist"));
  }
  if (fs::exists(output, ec) && fs::equivalent(input, output, ec))
  {
    throw UsageError("OUTPUT_DIR must differ from INPUT_DIR (the outputs are meshes too)");
  }
}

/// This rank's meshes: i % ranks == rank, in name order.
std::vector<const MeshFile*> meshesOf(const Rank& rank, const std::vector<MeshFile>& meshes)
{
  std::vector<const MeshFile*> mine;
  for (std::size_t i = 0; i < meshes.size(); ++i)
  {
    if (static_cast<int>(i % rank.count) == rank.index)
    {
      mine.push_back(&meshes[i]);
    }
  }
  return mine;
}
} // namespace

int runBatch(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, batchCommand());
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("batch needs one input folder and -o OUTPUT_DIR");
  }
  const fs::path input = args.positional[0];
  const fs::path output = *args.get("--output");
  checkFolders(input, output);
  std::error_code ec;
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

  const std::vector<const MeshFile*> mine = meshesOf(rank, meshes);
  BatchProgress progress(terminal, static_cast<int>(mine.size()), rank, args.flag("--quiet"));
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
            << " failed of " << mine.size() << " meshes"
            << (rank.count > 1 ? " (rank " + std::to_string(rank.index) + " of " + std::to_string(rank.count) + ", " +
                     std::to_string(meshes.size()) + " meshes in all)"
                               : std::string())
            << " in " << std::fixed << std::setprecision(1) << secondsSince(start) << " s; summary "
            << (output / "summary.csv").string() << "\n";
  return counts["failed"] == 0 && summaryWritten ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace cli
} // namespace lps
