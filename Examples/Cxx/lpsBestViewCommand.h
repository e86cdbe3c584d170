// lps bestview: best-view selection (vtkBestViewSelector) on a mesh, the chosen view rendered coloured by f.
#pragma once

namespace lps
{
namespace cli
{

/// argv[1] is "bestview"; returns the process exit code (0 ok, 1 failure); throws UsageError (lpsArguments.h) on
/// bad arguments. Prints the camera and U on stdout.
int runBestView(int argc, char** argv);

} // namespace cli
} // namespace lps
