// lps evaluate-segmentation: the Princeton Segmentation Benchmark's scores of one segmentation (or a trivial
// baseline) against one or more ground truths of the same mesh.
#pragma once

namespace lps
{
namespace cli
{

/// argv[1] is "evaluate-segmentation"; returns the process exit code (0 ok, 1 failure), messages on stderr, scores
/// on stdout; throws UsageError (lpsArguments.h) on bad arguments and HelpRequested on --help, as every command.
int runEvaluateSegmentation(int argc, char** argv);

} // namespace cli
} // namespace lps
