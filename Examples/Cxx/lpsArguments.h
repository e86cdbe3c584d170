// The argument handling the lps commands share: option parsing, --timing, --threads and the signature options
// (moved here from lps.cxx so that commands in their own files, e.g. lpsBestViewCommand.cxx, use the same code).
#pragma once

#include "vtkLaplacianPyramidSignature.h"

#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <chrono>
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

/// Splits argv into positionals and --options (flags take no value, the rest exactly one).
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  Arguments() = default; // options set in code (lps batch hands each step its options this way)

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

inline void setUpThreads(const Arguments& args)
{
  vtkSMPTools::SetBackend("STDThread");
  const int threads = args.integer("--threads", 0);
  if (threads < 0)
  {
    throw UsageError("--threads expects a count ≥ 1");
  }
  vtkSMPTools::Initialize(threads);
}

inline const std::vector<std::string> SignatureOptions = { "--levels", "--sigma-factor", "--sigma", "--normalize",
  "--gaussian", "--laplacian" };

inline std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A vtkLaplacianPyramidSignature set from the signature options.
inline vtkSmartPointer<vtkLaplacianPyramidSignature> signatureFilter(const Arguments& args)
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

} // namespace cli
} // namespace lps
