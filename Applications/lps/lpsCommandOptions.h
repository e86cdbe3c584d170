// Option specs and checks several lps commands share (the commands' own specs are in their files).
#pragma once

#include "lpsArguments.h"
#include "lpsMeshIO.h"
#include "lpsOutputPaths.h"
#include "lpsSteps.h"

#include "vtkContextSignature.h"

#include <cstdio>
#include <fstream>
#include <iostream>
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

/// One positional input and -o: "NAME needs one input mesh and -o OUT" otherwise, and -o's extension checked.
inline void requireInputAndOutput(
  const Arguments& args, const std::string& command, const std::vector<std::string>& extensions)
{
  if (args.positional.size() != 1 || !args.get("--output"))
  {
    throw UsageError(command + " needs one input mesh and -o OUT" + (extensions.size() == 1 ? extensions[0] : ".vtp"));
  }
  checkOutputPath(*args.get("--output"), "-o", extensions);
}

/// The input mesh (the one positional argument), its read timed; nullptr after an error on stderr.
inline vtkSmartPointer<vtkPolyData> readInput(const Arguments& args, StageTimer& timer)
{
  vtkSmartPointer<vtkPolyData> mesh = readMesh(args.positional[0]);
  if (mesh)
  {
    timer.stage("read");
  }
  return mesh;
}

/// A result mesh to -o, reported; false after an error on stderr.
inline bool writeOutputMesh(vtkPolyData* mesh, const Arguments& args)
{
  const std::string path = *args.get("--output");
  if (!writePolyData(mesh, path))
  {
    return false;
  }
  reportWritten(path, meshContents(mesh, path));
  return true;
}

/// --size WxH, each in lowest..highest; width and height keep their defaults when it is not given.
inline void pictureSize(const Arguments& args, int lowest, int highest, int& width, int& height)
{
  if (const auto size = args.get("--size"))
  {
    char rest = 0;
    if (std::sscanf(size->c_str(), "%dx%d%c", &width, &height, &rest) != 2 || width < lowest || height < lowest ||
      width > highest || height > highest)
    {
      throw UsageError("--size expects WxH between " + std::to_string(lowest) + " and " + std::to_string(highest) +
        ", got '" + *size + "'");
    }
  }
}

/// Writes text to path and reports it as `what`; false after an error on stderr.
inline bool writeTextFile(const std::string& path, const std::string& text, const std::string& what)
{
  std::ofstream out(path);
  out << text;
  out.close(); // written out before its size is reported (and a failed flush is an error)
  if (!out)
  {
    std::cerr << "lps: error: cannot write '" << path << "'\n";
    return false;
  }
  reportWritten(path, what);
  return true;
}

} // namespace cli
} // namespace lps
