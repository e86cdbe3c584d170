// lps curve: the signature of chosen points as curves over the levels (the paper's Figs. 3-4), as CSV and a plot.
#pragma once

namespace lps
{
namespace cli
{

/// argv[1] is "curve"; returns the process exit code (0 ok, 1 failure); throws UsageError (lpsArguments.h) on bad
/// arguments. Prints the CSV table on stdout.
int runCurve(int argc, char** argv);

} // namespace cli
} // namespace lps
