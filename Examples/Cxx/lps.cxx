// lps: the command-line face of the LaplacianPyramid filters. Every step is a filter of the module; this file
// only parses arguments, reads, runs the pipeline and writes.
#include "lpsMeshIO.h"
#include "lpsMessages.h"
#include "lpsRender.h"

#include "vtkContextSignature.h"
#include "vtkHeatKernelSignature.h"
#include "vtkSignatureMatcher.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkWaveKernelSignature.h"

#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{

const char* const Usage = R"(usage:
  lps signature IN -o OUT.vtp [--levels 30] [--sigma-factor 1.0] [--sigma S]
                [--normalize none|edge|area] [--gaussian fixed|updated]
                [--laplacian updated|fixed] [--delta] [--png OUT.png [--png-level K]] [--timing]
  lps context IN -o OUT.vtp [--rings 10] [signature options, used when IN has no LPS array]
  lps match TARGET [--source SOURCE] --point ID [-k 3] [--merge-factor 10] [--include-source]
                -o OUT.vtp [--candidates OUT.csv] [--rings 10] [signature options]
  lps hks IN -o OUT.vtp [--eigenpairs 100] [--times 100]
  lps wks IN -o OUT.vtp [--eigenpairs 100] [--energies 100]
  lps render IN.vtp -o OUT.png [--array LPS] [--level K] [--size WxH]
  lps --version | --help

IN: .off .ply .obj .stl .vtk .vtp. The signature is the point array LPS (one component per level).
Options common to all commands: --threads N (default: all cores).
)";

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Splits argv into positionals and --options (flags take no value, the rest exactly one).
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  Arguments(int argc, char** argv, int first, const std::vector<std::string>& valued,
    const std::vector<std::string>& flags)
  {
    for (int i = first; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg.size() > 1 && arg[0] == '-' && !(arg.size() > 1 && (std::isdigit(arg[1]) || arg[1] == '.')))
      {
        const std::string name = arg == "-o" ? "--output" : arg;
        if (std::find(flags.begin(), flags.end(), name) != flags.end())
        {
          this->options[name] = "1";
        }
        else if (std::find(valued.begin(), valued.end(), name) != valued.end())
        {
          if (i + 1 >= argc)
          {
            throw UsageError(arg + " needs a value");
          }
          this->options[name] = argv[++i];
        }
        else
        {
          throw UsageError("unknown option " + arg);
        }
      }
      else
      {
        this->positional.push_back(arg);
      }
    }
  }

  std::optional<std::string> get(const std::string& name) const
  {
    const auto it = this->options.find(name);
    return it == this->options.end() ? std::nullopt : std::optional<std::string>(it->second);
  }

  bool flag(const std::string& name) const { return this->options.count(name) > 0; }

  double number(const std::string& name, double fallback) const
  {
    const auto value = this->get(name);
    if (!value)
    {
      return fallback;
    }
    std::size_t used = 0;
    double x = 0.0;
    try
    {
      x = std::stod(*value, &used);
    }
    catch (const std::exception&)
    {
      used = 0;
    }
    if (used == 0 || used != value->size())
    {
      throw UsageError(name + " expects a number, got '" + *value + "'");
    }
    return x;
  }

  int integer(const std::string& name, int fallback) const
  {
    const double x = this->number(name, fallback);
    if (x != static_cast<double>(static_cast<int>(x)))
    {
      throw UsageError(name + " expects an integer, got '" + *this->get(name) + "'");
    }
    return static_cast<int>(x);
  }

  int choice(const std::string& name, const std::map<std::string, int>& choices, int fallback) const
  {
    const auto value = this->get(name);
    if (!value)
    {
      return fallback;
    }
    const auto it = choices.find(*value);
    if (it == choices.end())
    {
      std::string known;
      for (const auto& [key, unused] : choices)
      {
        known += (known.empty() ? "" : "|") + key;
      }
      throw UsageError(name + " expects " + known + ", got '" + *value + "'");
    }
    return it->second;
  }
};

/// --timing: the wall time of each stage, on stderr.
class StageTimer
{
public:
  explicit StageTimer(bool enabled)
    : Enabled(enabled)
  {
  }

  void stage(const char* name, const std::vector<std::pair<const char*, double>>& parts = {})
  {
    const auto now = Clock::now();
    if (this->Enabled)
    {
      std::cerr << "lps: timing: " << name << " " << seconds(this->Last, now) << " s";
      for (const auto& [part, value] : parts)
      {
        std::cerr << " (" << part << " " << value << " s)";
      }
      std::cerr << "\n";
    }
    this->Last = now;
  }

  void total() const
  {
    if (this->Enabled)
    {
      std::cerr << "lps: timing: total " << seconds(this->Start, Clock::now()) << " s\n";
    }
  }

private:
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point from, Clock::time_point to)
  {
    return std::chrono::duration<double>(to - from).count();
  }
  bool Enabled;
  Clock::time_point Start = Clock::now();
  Clock::time_point Last = Start;
};

void setUpThreads(const Arguments& args)
{
  vtkSMPTools::SetBackend("STDThread");
  const int threads = args.integer("--threads", 0);
  if (threads < 0)
  {
    throw UsageError("--threads expects a count ≥ 1");
  }
  vtkSMPTools::Initialize(threads);
}

const std::vector<std::string> SignatureOptions = { "--levels", "--sigma-factor", "--sigma", "--normalize",
  "--gaussian", "--laplacian" };

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A vtkLaplacianPyramidSignature set from the signature options.
vtkSmartPointer<vtkLaplacianPyramidSignature> signatureFilter(const Arguments& args)
{
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->SetNumberOfLevels(args.integer("--levels", 30));
  filter->SetSigmaFactor(args.number("--sigma-factor", 1.0));
  filter->SetSigma(args.number("--sigma", 0.0));
  filter->SetScaleNormalization(args.choice("--normalize",
    { { "none", vtkLaplacianPyramidSignature::NORMALIZATION_NONE },
      { "edge", vtkLaplacianPyramidSignature::NORMALIZATION_MEAN_EDGE_LENGTH },
      { "area", vtkLaplacianPyramidSignature::NORMALIZATION_SQRT_AREA } },
    vtkLaplacianPyramidSignature::NORMALIZATION_NONE));
  filter->SetGaussianWeights(args.choice("--gaussian",
    { { "fixed", vtkLaplacianPyramidSignature::GAUSSIAN_FIXED },
      { "updated", vtkLaplacianPyramidSignature::GAUSSIAN_UPDATED } },
    vtkLaplacianPyramidSignature::GAUSSIAN_FIXED));
  filter->SetLaplacianWeights(args.choice("--laplacian",
    { { "updated", vtkLaplacianPyramidSignature::LAPLACIAN_UPDATED },
      { "fixed", vtkLaplacianPyramidSignature::LAPLACIAN_FIXED } },
    vtkLaplacianPyramidSignature::LAPLACIAN_UPDATED));
  return filter;
}

/// The mesh with its context signature: LPS computed first when the mesh has none (with the signature options).
vtkSmartPointer<vtkPolyData> withContext(vtkPolyData* mesh, const Arguments& args, const std::string& name)
{
  vtkSmartPointer<vtkPolyData> current = mesh;
  if (!mesh->GetPointData()->GetArray("LPS"))
  {
    vtkSmartPointer<vtkLaplacianPyramidSignature> signature = signatureFilter(args);
    signature->SetInputData(mesh);
    if (!lps::cli::updateReportingErrors(signature) || signature->GetOutput()->GetNumberOfPoints() == 0)
    {
      std::cerr << "lps: error: the signature of '" << name << "' failed\n";
      return nullptr;
    }
    current = signature->GetOutput();
  }
  if (mesh->GetPointData()->GetArray("ContextLPS") && current == mesh && !args.get("--rings"))
  {
    return current; // already there, and no other ring count asked for
  }
  auto context = vtkSmartPointer<vtkContextSignature>::New();
  context->SetNumberOfRings(args.integer("--rings", 10));
  context->SetInputData(current);
  if (!lps::cli::updateReportingErrors(context) || context->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: the context signature of '" << name << "' failed\n";
    return nullptr;
  }
  return context->GetOutput();
}

int runSignature(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
    with({ "--output", "--png", "--png-level", "--threads" }, SignatureOptions), { "--delta", "--timing" });
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("signature needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkLaplacianPyramidSignature> filter = signatureFilter(args);
  filter->SetOutputDeltaCoordinates(args.flag("--delta"));
  const int pngLevel = args.integer("--png-level", 1);
  if (args.get("--png") && (pngLevel < 1 || pngLevel > filter->GetNumberOfLevels()))
  {
    throw UsageError("--png-level must be in 1.." + std::to_string(filter->GetNumberOfLevels()));
  }

  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  filter->SetInputData(mesh);
  if (!lps::cli::updateReportingErrors(filter))
  {
    std::cerr << "lps: error: the signature of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  timer.stage("signature", { { "operator build", filter->GetOperatorBuildSeconds() },
                             { "levels", filter->GetLevelsSeconds() } });
  vtkPolyData* output = filter->GetOutput();
  if (output->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: '" << args.positional[0] << "' gave no signature (no triangles?)\n";
    return EXIT_FAILURE;
  }
  if (!lps::cli::writePolyData(output, *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  if (const auto png = args.get("--png"))
  {
    lps::cli::RenderOptions render;
    render.component = pngLevel - 1;
    if (!lps::cli::renderColorMap(output, render, *png))
    {
      return EXIT_FAILURE;
    }
    timer.stage("render");
  }
  timer.total();
  return EXIT_SUCCESS;
}

/// lps hks / lps wks: the spectral baselines, with the same input and output handling as signature.
int runSpectral(int argc, char** argv, vtkSpectralSignatureFilter* filter, const char* samplesOption)
{
  const Arguments args(argc, argv, 2, { "--output", "--eigenpairs", samplesOption, "--threads" }, { "--timing" });
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError(std::string(argv[1]) + " needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  filter->SetNumberOfEigenpairs(args.integer("--eigenpairs", 100));
  filter->SetNumberOfSamples(args.integer(samplesOption, 100));
  StageTimer timer(args.flag("--timing"));
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  timer.stage("read");
  filter->SetInputData(mesh);
  if (!lps::cli::updateReportingErrors(filter) || filter->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: " << argv[1] << " of '" << args.positional[0] << "' failed\n";
    return EXIT_FAILURE;
  }
  timer.stage(argv[1]);
  if (!lps::cli::writePolyData(filter->GetOutput(), *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  timer.stage("write");
  timer.total();
  return EXIT_SUCCESS;
}

int runContext(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, with({ "--output", "--rings", "--threads" }, SignatureOptions), {});
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("context needs one input mesh and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  vtkSmartPointer<vtkPolyData> result = withContext(mesh, args, args.positional[0]);
  return result && lps::cli::writePolyData(result, *args.get("--output")) ? EXIT_SUCCESS : EXIT_FAILURE;
}

int runMatch(int argc, char** argv)
{
  const Arguments args(argc, argv, 2,
    with({ "--output", "--source", "--point", "-k", "--merge-factor", "--candidates", "--rings", "--threads" },
      SignatureOptions),
    { "--include-source" });
  if (args.positional.size() != 1 || !args.get("--output") || !args.get("--point"))
  {
    throw UsageError("match needs one target mesh, --point ID and -o OUT.vtp");
  }
  setUpThreads(args);
  vtkSmartPointer<vtkPolyData> target = lps::cli::readMesh(args.positional[0]);
  if (!target || !(target = withContext(target, args, args.positional[0])))
  {
    return EXIT_FAILURE;
  }
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  matcher->SetInputData(target);
  if (const auto sourcePath = args.get("--source"))
  {
    vtkSmartPointer<vtkPolyData> source = lps::cli::readMesh(*sourcePath);
    if (!source || !(source = withContext(source, args, *sourcePath)))
    {
      return EXIT_FAILURE;
    }
    matcher->SetSourceData(source);
  }
  matcher->SetSourcePointId(args.integer("--point", 0));
  matcher->SetNumberOfCandidates(args.integer("-k", 3));
  matcher->SetMergeDistanceFactor(args.number("--merge-factor", 10.0));
  matcher->SetIncludeSource(args.flag("--include-source"));
  if (!lps::cli::updateReportingErrors(matcher) || matcher->GetOutput()->GetNumberOfPoints() == 0)
  {
    std::cerr << "lps: error: matching failed\n";
    return EXIT_FAILURE;
  }
  if (!lps::cli::writePolyData(matcher->GetOutput(0), *args.get("--output")))
  {
    return EXIT_FAILURE;
  }
  vtkPolyData* candidates = matcher->GetOutput(1);
  std::ostringstream table;
  table << "rank,point_id,chi_square,x,y,z\n";
  for (vtkIdType i = 0; i < candidates->GetNumberOfPoints(); ++i)
  {
    double p[3];
    candidates->GetPoint(i, p);
    table << candidates->GetPointData()->GetArray("Rank")->GetTuple1(i) << ","
          << static_cast<long long>(candidates->GetPointData()->GetArray("PointId")->GetTuple1(i)) << ","
          << std::setprecision(10) << candidates->GetPointData()->GetArray("ChiSquareDistance")->GetTuple1(i) << ","
          << p[0] << "," << p[1] << "," << p[2] << "\n";
  }
  std::cout << table.str();
  if (const auto csv = args.get("--candidates"))
  {
    std::ofstream out(*csv);
    out << table.str();
    if (!out)
    {
      std::cerr << "lps: error: cannot write '" << *csv << "'\n";
      return EXIT_FAILURE;
    }
  }
  return EXIT_SUCCESS;
}

int runRender(int argc, char** argv)
{
  const Arguments args(argc, argv, 2, { "--output", "--array", "--level", "--size", "--threads" }, {});
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError("render needs one input mesh and -o OUT.png");
  }
  lps::cli::RenderOptions render;
  render.arrayName = args.get("--array").value_or("LPS");
  render.component = args.integer("--level", 1) - 1;
  if (const auto size = args.get("--size"))
  {
    if (std::sscanf(size->c_str(), "%dx%d", &render.width, &render.height) != 2 || render.width < 16 ||
      render.height < 16 || render.width > 8192 || render.height > 8192)
    {
      throw UsageError("--size expects WxH between 16 and 8192, got '" + *size + "'");
    }
  }
  vtkSmartPointer<vtkPolyData> mesh = lps::cli::readMesh(args.positional[0]);
  if (!mesh)
  {
    return EXIT_FAILURE;
  }
  return lps::cli::renderColorMap(mesh, render, *args.get("--output")) ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace

int main(int argc, char** argv)
{
  if (argc < 2)
  {
    std::cerr << Usage;
    return 2;
  }
  const std::string command = argv[1];
  lps::cli::installCommandLineOutputWindow();
  try
  {
    if (command == "--version")
    {
      std::cout << "lps " << LPS_VERSION << "\n";
      return EXIT_SUCCESS;
    }
    if (command == "--help" || command == "-h" || command == "help")
    {
      std::cout << Usage;
      return EXIT_SUCCESS;
    }
    if (command == "signature")
    {
      return runSignature(argc, argv);
    }
    if (command == "render")
    {
      return runRender(argc, argv);
    }
    if (command == "context")
    {
      return runContext(argc, argv);
    }
    if (command == "match")
    {
      return runMatch(argc, argv);
    }
    if (command == "hks")
    {
      return runSpectral(argc, argv, vtkSmartPointer<vtkHeatKernelSignature>::New(), "--times");
    }
    if (command == "wks")
    {
      return runSpectral(argc, argv, vtkSmartPointer<vtkWaveKernelSignature>::New(), "--energies");
    }
    throw UsageError("unknown command '" + command + "'");
  }
  catch (const UsageError& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n\n" << Usage;
    return 2;
  }
  catch (const std::exception& e)
  {
    std::cerr << "lps: error: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
}
