// Option specs and checks several lps commands share (the commands' own specs are in their files).
#pragma once

#include "lpsArguments.h"

#include "vtkContextSignature.h"

#include <string>
#include <vector>

namespace lps
{
namespace cli
{

inline const OptionSpec MeshOutput = { "--output", "OUT",
  "the output mesh (required): .vtp/.vtk keep every array, .ply/.stl/.obj the geometry" };
inline const std::vector<OptionSpec> PictureOptions = {
  { "--png", "OUT.png", "also render a picture of the result (needs an X display: xvfb-run -a)" },
  { "--clip", "P", "colour range from the P-th to the (100-P)-th percentile, 0..49; 0 = full range (default 2)" },
};

/// --rings of context and match.
inline const std::vector<OptionSpec> RingsOption = { { "--rings", "NR",
  "Context: average the signature over scales 0..NR, >= 0 (default " +
    shownDefault(vtkContextSignature::DefaultRobustNumberOfScales) +
    "): heat-average scales of the robust signature, BFS hop rings of the paper's (default " +
    shownDefault(vtkContextSignature::DefaultNumberOfRings) + ")" } };

/// The picture options of a command: --clip in 0..49.
inline double clipPercent(const Arguments& args)
{
  const double clip = args.number("--clip", 2.0);
  if (!(clip >= 0.0 && clip < 50.0))
  {
    throw UsageError("--clip expects a percentile in 0..49 (0 = full range; default 2)");
  }
  return clip;
}

} // namespace cli
} // namespace lps
