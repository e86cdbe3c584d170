// lps: the command-line face of the LaplacianPyramid filters. Every step is a filter of the module; each command
// is in its own file (lps<Name>Command.cxx), and this one only finds the command and runs it.
#include "lpsArguments.h"
#include "lpsBatchCommand.h"
#include "lpsBestViewCommand.h"
#include "lpsCommands.h"
#include "lpsCurveCommand.h"
#include "lpsEvaluateSegmentationCommand.h"
#include "lpsMessages.h"

#include "LargePageAllocator.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif
#if defined(__linux__)
#include <unistd.h>
#endif

namespace
{

/// A command: its name, its line in lps --help, what runs it, and whether the robust signature is its default
/// (where it wins every measured use; bestview and curve read levels of the paper's).
struct Command
{
  std::string name;
  std::string summary;
  int (*run)(int argc, char** argv);
  bool robustByDefault;
};

/// Every command, in the order lps --help lists them.
const std::vector<Command>& commandTable()
{
  static const std::vector<Command> commands = {
    { "signature", "the 3DLPS of a mesh (point array LPS)", lps::cli::runSignature, true },
    { "context", "Context 3DLPS (point array ContextLPS)", lps::cli::runContext, true },
    { "match", "correspondence candidates of a point by the chi-square distance of Context 3DLPS", lps::cli::runMatch,
      true },
    { "segment", "label-swop segmentation into n segments (cell array SegmentId)", lps::cli::runSegment, true },
    { "curve", "the signature of chosen points over the levels, as CSV and a plot", lps::cli::runCurve, false },
    { "bestview", "the view that shows the most of the signature, rendered to PNG", lps::cli::runBestView, false },
    { "render", "a picture of a point array's colour map", lps::cli::runRender, false },
    { "hks", "the heat kernel signature (spectral baseline)", lps::cli::runHks, false },
    { "wks", "the wave kernel signature (spectral baseline)", lps::cli::runWks, false },
    { "evaluate-segmentation", "Princeton benchmark scores of a segmentation against human ones",
      lps::cli::runEvaluateSegmentation, false },
    { "batch", "the steps above on every mesh of a folder, resumable, across MPI ranks", lps::cli::runBatch, true },
  };
  return commands;
}

const Command* findCommand(const std::string& name)
{
  for (const Command& command : commandTable())
  {
    if (command.name == name)
    {
      return &command;
    }
  }
  return nullptr;
}

/// "unknown command 'sig'; did you mean 'signature'? ...": the commands it begins, or one edit or two away.
std::string unknownCommand(const std::string& given)
{
  const auto distance = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
    {
      row[j] = j;
    }
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
      std::size_t diagonal = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
      {
        const std::size_t above = row[j];
        row[j] = std::min({ row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1) });
        diagonal = above;
      }
    }
    return row[b.size()];
  };
  std::vector<std::string> close;
  for (const Command& entry : commandTable())
  {
    const std::string& name = entry.name;
    if ((given.size() >= 2 && name.rfind(given, 0) == 0) || distance(given, name) <= 2)
    {
      close.push_back("'" + name + "'");
    }
  }
  std::string text = "unknown command '" + given + "'";
  if (!close.empty())
  {
    text += "; did you mean " + close[0];
    for (std::size_t i = 1; i < close.size(); ++i)
    {
      text += (i + 1 == close.size() ? " or " : ", ") + close[i];
    }
    text += "?";
  }
  return text + " (lps --help lists the commands)";
}

/// lps --help: the commands, a line each.
std::string generalHelp()
{
  std::string text = "usage: lps COMMAND [options]      lps COMMAND --help shows a command's options\n\ncommands:\n";
  for (const Command& command : commandTable())
  {
    std::string left = command.name;
    left.resize(22, ' ');
    text += "  " + left + command.summary + "\n";
  }
  text += "\n  lps --version    the version\n\nMeshes in: .off .ply .obj .stl .vtk .vtp. Out: .vtp .vtk (every array), "
          ".ply .stl .obj (geometry).\nEvery command uses all cores (--threads N) and shows progress on stderr for "
          "long work (--quiet).\n";
  return text;
}

/// The heap set up for few page faults: glibc gives blocks of 32 MiB and more back to the kernel when they are freed,
/// and a new one costs its page faults again (the robust signature and context free and allocate some 100 MB of level
/// buffers), so freed memory stays in the heap for reuse; and the heap's first GiB (address space only, until it is
/// used) is advised as transparent huge pages, as glibc's glibc.malloc.hugetlb=1 tunable would (which can only be set
/// before the program starts): the many arrays of a few MB (positions, normals, VTK's arrays) then fault 2 MiB at a
/// time. The robust 100k-vertex run: 0.73–0.77 s → 0.57–0.61 s (Documentation/robustness.md, "Speed"). The process
/// holds its peak memory until it exits; LPS_NO_HUGEPAGES=1 skips the advice.
void reuseFreedMemory()
{
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  mallopt(M_TRIM_THRESHOLD, INT_MAX);
#if defined(__linux__)
  if (lps::hugePagesAdvised())
  {
    constexpr std::size_t Reserve = std::size_t(1) << 30;
    constexpr std::uintptr_t HugePage = std::uintptr_t(2) << 20;
    const std::uintptr_t before = reinterpret_cast<std::uintptr_t>(sbrk(0));
    mallopt(M_TOP_PAD, static_cast<int>(Reserve));
    void* probe = std::malloc(std::size_t(1) << 20); // grows the heap by the reserve now
    if (probe)
    {
      *static_cast<volatile char*>(probe) = 0; // used: the compiler may not drop the allocation
    }
    const std::uintptr_t after = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t first = (before + HugePage - 1) / HugePage * HugePage;
    if (after > first)
    {
      lps::adviseHugePages(reinterpret_cast<void*>(first), after - first);
    }
    std::free(probe);
    mallopt(M_TOP_PAD, 128 * 1024); // glibc's default again
  }
#endif
#endif
}
} // namespace

int main(int argc, char** argv)
{
  reuseFreedMemory();
  if (argc < 2)
  {
    std::cerr << generalHelp();
    return 2;
  }
  const std::string command = argv[1];
  lps::cli::installCommandLineOutputWindow();
  const Command* known = findCommand(command);
  try
  {
    if (command == "--version")
    {
      std::cout << "lps " << LPS_VERSION << "\n";
      return EXIT_SUCCESS;
    }
    if (command == "--help" || command == "-h" || command == "help")
    {
      std::cout << generalHelp();
      return EXIT_SUCCESS;
    }
    if (!known)
    {
      throw lps::cli::UsageError(unknownCommand(command));
    }
    lps::cli::robustByDefault() = known->robustByDefault;
    return known->run(argc, argv);
  }
  catch (const lps::cli::HelpRequested& help)
  {
    std::cout << help.text;
    return EXIT_SUCCESS;
  }
  catch (const lps::cli::UsageError& e)
  {
    // One line: the error, and where the command's options are listed (for a command that exists).
    std::cerr << "lps: error: " << e.what() << (known ? " (lps " + command + " --help shows its options)" : "") << "\n";
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
