// The argument handling the lps commands share: option parsing, --timing, --threads and the signature options
// (moved here from lps.cxx so that commands in their own files, e.g. lpsBestViewCommand.cxx, use the same code).
#pragma once

#include "vtkLaplacianPyramidSignature.h"
#include "vtkLaplacianPyramidThreading.h"

#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace lps
{
namespace cli
{

struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// One option of a command: what its parser accepts and what its --help says.
struct OptionSpec
{
  std::string name;  ///< "--levels"
  std::string value; ///< the value's placeholder ("M"); empty for a flag
  std::string help;  ///< what it does, its range and its default
};

/// A command: its synopsis, its one-line summary (lps --help) and its options (lps CMD --help).
struct CommandSpec
{
  std::string name;
  std::string synopsis; ///< after "lps NAME "
  std::string summary;
  std::vector<OptionSpec> options;
  std::string notes;                   ///< printed after the options
  std::vector<std::string> repeatable; ///< options that may be given several times (Arguments::all)
};

/// Thrown by Arguments when --help or -h is given; main prints `text` and exits 0.
struct HelpRequested
{
  std::string text;
};

/// An option's name as --help shows it: --output also answers to -o.
inline std::string shownName(const OptionSpec& option)
{
  return option.name == "--output" ? "-o, --output" : option.name;
}

/// text broken at spaces into lines of at most `columns` characters (a longer word keeps its own line).
inline std::vector<std::string> wrappedLines(const std::string& text, std::size_t columns)
{
  std::vector<std::string> lines(1);
  std::size_t start = 0;
  while (start <= text.size())
  {
    const std::size_t end = std::min(text.find(' ', start), text.size());
    const std::string word = text.substr(start, end - start);
    if (!lines.back().empty() && lines.back().size() + 1 + word.size() > columns)
    {
      lines.emplace_back();
    }
    lines.back() += (lines.back().empty() ? "" : " ") + word;
    start = end + 1;
  }
  return lines;
}

/// The --help text of a command: usage, summary, one line per option.
inline std::string commandHelp(const CommandSpec& command)
{
  std::string text = "usage: lps " + command.name + " " + command.synopsis + "\n\n";
  for (const std::string& line : wrappedLines(command.summary, 100))
  {
    text += line + "\n";
  }
  if (!command.options.empty())
  {
    text += "\noptions:\n";
  }
  std::size_t width = 0;
  for (const OptionSpec& option : command.options)
  {
    width = std::max(width, shownName(option).size() + (option.value.empty() ? 0 : option.value.size() + 1));
  }
  const std::size_t columns = std::max<std::size_t>(40, 100 - (width + 4));
  for (const OptionSpec& option : command.options)
  {
    std::string left = shownName(option) + (option.value.empty() ? "" : " " + option.value);
    left.resize(width, ' ');
    const std::vector<std::string> lines = wrappedLines(option.help, columns);
    for (std::size_t i = 0; i < lines.size(); ++i)
    {
      text += (i == 0 ? "  " + left : std::string(width + 2, ' ')) + "  " + lines[i] + "\n";
    }
  }
  if (!command.notes.empty())
  {
    text += "\n" + command.notes;
  }
  return text;
}

inline std::vector<OptionSpec> with(std::vector<OptionSpec> a, const std::vector<OptionSpec>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// Splits argv into positionals and --options (flags take no value, the rest exactly one).
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;
  std::map<std::string, std::vector<std::string>> repeated;

  Arguments() = default; // options set in code (lps batch hands each step its options this way)

  /// Parses argv[first..] against the command's options; throws HelpRequested on --help or -h and UsageError on
  /// an unknown, incomplete or repeated option.
  Arguments(int argc, char** argv, int first, const CommandSpec& command)
  {
    std::vector<std::string> valued, flags;
    for (const OptionSpec& option : command.options)
    {
      (option.value.empty() ? flags : valued).push_back(option.name);
    }
    for (int i = first; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg == "--help" || arg == "-h")
      {
        throw HelpRequested{ commandHelp(command) };
      }
    }
    this->Repeatable = command.repeatable;
    this->parse(argc, argv, first, valued, flags);
  }

  Arguments(
    int argc, char** argv, int first, const std::vector<std::string>& valued, const std::vector<std::string>& flags)
  {
    this->parse(argc, argv, first, valued, flags);
  }

  /// Every value of a repeatable option, in the order given (the first is also get()'s).
  std::vector<std::string> all(const std::string& name) const
  {
    const auto it = this->repeated.find(name);
    return it == this->repeated.end() ? std::vector<std::string>() : it->second;
  }

  std::optional<std::string> get(const std::string& name) const
  {
    const auto it = this->options.find(name);
    return it == this->options.end() ? std::nullopt : std::optional<std::string>(it->second);
  }

  bool flag(const std::string& name) const { return this->options.count(name) > 0; }

private:
  std::vector<std::string> Repeatable;

  void parse(
    int argc, char** argv, int first, const std::vector<std::string>& valued, const std::vector<std::string>& flags)
  {
    for (int i = first; i < argc; ++i)
    {
      const std::string arg = argv[i];
      if (arg.size() > 1 && arg[0] == '-' && !(arg.size() > 1 && (std::isdigit(arg[1]) || arg[1] == '.')))
      {
        const std::string name = arg == "-o" ? "--output" : arg;
        const bool repeatable =
          std::find(this->Repeatable.begin(), this->Repeatable.end(), name) != this->Repeatable.end();
        if (repeatable && i + 1 < argc)
        {
          this->repeated[name].push_back(argv[i + 1]);
          this->options.emplace(name, argv[++i]);
          continue;
        }
        if (this->options.count(name))
        {
          // The last value silently winning hides typos in long command lines.
          throw UsageError(arg + " is given twice; give it once");
        }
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

public:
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

  /// The value of a choice option; the choices in the order the message lists them, the default first.
  int choice(const std::string& name, const std::vector<std::pair<std::string, int>>& choices, int fallback) const
  {
    const auto value = this->get(name);
    if (!value)
    {
      return fallback;
    }
    const auto it = std::find_if(
      choices.begin(), choices.end(), [&](const std::pair<std::string, int>& c) { return c.first == *value; });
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

/// Options every command takes.
inline const std::vector<OptionSpec> CommonOptionSpecs = {
  { "--threads", "N",
    "worker threads, 0..1024; 0 = one per core (default: one per core, unless VTK_SMP_BACKEND_IN_USE chooses a "
    "backend or this is one of several MPI ranks)" },
  { "--quiet", "", "no progress and no 'wrote' line on stderr (errors and warnings still show)" },
  { "--help", "", "this help" },
};

/// --timing, taken by the commands whose stages take long.
inline const OptionSpec TimingOption = { "--timing", "", "print each stage's wall time on stderr" };

/// Does this command compute the robust signature unless --paper is given? Set by each command before it parses:
/// the commands whose measured uses the robust mode wins (Documentation/robustness.md, "Which mode, where").
inline bool& robustByDefault()
{
  static bool robust = false;
  return robust;
}

/// Is progress (and the closing 'wrote' line) shown on stderr? Off with --quiet and inside lps batch.
inline bool& progressShown()
{
  static bool shown = true;
  return shown;
}

/// --precision, taken by the commands that write meshes.
inline const OptionSpec PrecisionOption = { "--precision", "single|double",
  "the signature arrays in the output (LPS, ContextLPS, HKS, WKS): single (Float32, half the file) or double "
  "precision (default single; the robust ContextLPS is computed in single precision)" };

/// Are the signature arrays written in single precision (--precision single, the default)?
inline bool& singlePrecisionOutput()
{
  static bool single = true;
  return single;
}

/// --threads, --quiet and --precision: STDThread with N threads (0: one per core); without --threads, the
/// project's thread policy (vtkLaplacianPyramidThreading: every core, unless VTK_SMP_BACKEND_IN_USE chose a backend
/// or this is one of several MPI ranks).
inline void setUpThreads(const Arguments& args)
{
  singlePrecisionOutput() = args.choice("--precision", { { "single", 1 }, { "double", 0 } }, 1) == 1;
  const int threads = args.integer("--threads", 0);
  if (threads < 0 || threads > 1024)
  {
    throw UsageError("--threads expects 0..1024 (0 = one per core), got " + std::to_string(threads));
  }
  if (args.get("--threads"))
  {
    vtkSMPTools::SetBackend("STDThread");
    vtkSMPTools::Initialize(threads);
  }
  else if (vtkLaplacianPyramidThreading::UseEveryCoreByDefault())
  {
    vtkSMPTools::Initialize(0);
  }
  if (args.flag("--quiet"))
  {
    progressShown() = false;
  }
}

/// A default as --help shows it: "(default " + shownDefault(x) + ")", x the filter's own Default... constant, so
/// that the help never restates a number the filter could change.
inline std::string shownDefault(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%g", value);
  return text;
}

/// The options of the 3DLPS, shared by every command that computes it.
inline const std::vector<OptionSpec> SignatureOptionSpecs = {
  { "--levels", "M",
    "pyramid levels m, >= 1 (default " + shownDefault(vtkLaplacianPyramidSignature::DefaultNumberOfLevels) + ")" },
  { "--sigma-factor", "F",
    "Gaussian sigma = F x mean edge length, > 0 (default " +
      shownDefault(vtkLaplacianPyramidSignature::DefaultSigmaFactor) + ")" },
  { "--sigma", "S", "absolute sigma in mesh units, > 0; overrides --sigma-factor (default: unset)" },
  { "--normalize", "none|edge|area", "divide S by the mean edge length or sqrt area (default none)" },
  { "--gaussian", "fixed|updated", "G built once, or rebuilt on each level's positions (default fixed)" },
  { "--laplacian", "updated|fixed", "cotangent weights of each level, or of the input only (default updated)" },
  { "--robust", "",
    "the robust signature: scales in surface units, 16 levels (the default of signature, context, "
    "match, segment and batch)" },
  { "--paper", "", "the paper's signature, with the options above (the default of bestview and curve)" },
  { "--hole-caps", "P",
    "robust signature: boundary loops up to P x sqrt(area) long are capped before the heat steps and the context's "
    "averages, so that a hole changes the values only where surface is missing (>= 0, default 1; 0 = none)" },
};

/// The pyramid options of the paper's mode, which the robust signature's fixed scales replace.
inline const std::vector<const char*> PaperPyramidOptions = { "--levels", "--sigma-factor", "--sigma", "--normalize",
  "--gaussian", "--laplacian" };

/// Whether the signature asked for is the robust one: --robust or --paper, else the command's default.
inline bool robustAsked(const Arguments& args)
{
  if (args.flag("--robust") && args.flag("--paper"))
  {
    throw UsageError("--robust and --paper ask for two different signatures: give one");
  }
  return args.flag("--robust") || (!args.flag("--paper") && robustByDefault());
}

inline std::vector<std::string> namesOf(const std::vector<OptionSpec>& specs)
{
  std::vector<std::string> names;
  for (const OptionSpec& spec : specs)
  {
    names.push_back(spec.name);
  }
  return names;
}

inline const std::vector<std::string> SignatureOptions = namesOf(SignatureOptionSpecs);

inline std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A vtkLaplacianPyramidSignature set from the signature options.
inline vtkSmartPointer<vtkLaplacianPyramidSignature> signatureFilter(const Arguments& args)
{
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->SetNumberOfLevels(args.integer("--levels", vtkLaplacianPyramidSignature::DefaultNumberOfLevels));
  filter->SetSigmaFactor(args.number("--sigma-factor", vtkLaplacianPyramidSignature::DefaultSigmaFactor));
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
  filter->SetRobust(robustAsked(args));
  if (filter->GetRobust())
  {
    // The robust signature's scales are fixed in surface units: these options would be ignored.
    for (const char* paperOnly : PaperPyramidOptions)
    {
      if (!args.get(paperOnly))
      {
        continue;
      }
      if (args.flag("--robust"))
      {
        throw UsageError(std::string(paperOnly) + " sets the paper's pyramid, which --robust replaces (its 16 " +
          "scales are fixed in surface units): give one or the other");
      }
      throw UsageError(std::string(paperOnly) + " sets the paper's pyramid: add --paper for it (this command " +
        "computes the robust signature unless told, whose 16 scales are fixed in surface units)");
    }
  }
  if (args.get("--hole-caps"))
  {
    if (!filter->GetRobust())
    {
      throw UsageError("--hole-caps sets the robust signature's hole caps; the paper's signature (--paper) has none");
    }
    const double perimeter = args.number("--hole-caps", 0.0);
    if (!(perimeter >= 0.0) || !std::isfinite(perimeter))
    {
      throw UsageError(
        "--hole-caps expects a fraction of sqrt(area) >= 0 (0 = no caps), got " + *args.get("--hole-caps"));
    }
    filter->SetRobustHoleCapPerimeter(perimeter);
  }
  if (filter->GetNumberOfLevels() < 1)
  {
    throw UsageError("--levels expects at least 1, got " + *args.get("--levels"));
  }
  if (!(filter->GetSigmaFactor() > 0.0))
  {
    throw UsageError("--sigma-factor expects a number > 0, got " + *args.get("--sigma-factor"));
  }
  if (args.get("--sigma") && !(filter->GetSigma() > 0.0))
  {
    throw UsageError("--sigma expects a number > 0 in mesh units, got " + *args.get("--sigma"));
  }
  return filter;
}

/// Checks the signature options (types and ranges) before any work, for the commands that compute the signature
/// only when their input lacks it.
inline void checkSignatureOptions(const Arguments& args)
{
  signatureFilter(args);
}

} // namespace cli
} // namespace lps
