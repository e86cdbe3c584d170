// lps evaluate-segmentation: the Princeton Segmentation Benchmark's scores of one segmentation (or a trivial
// baseline) against one or more ground truths of the same mesh.
#pragma once

namespace lps
{
namespace cli
{

/// argv[1] is "evaluate-segmentation"; returns the process exit code (0 ok, 1 failure, 2 usage error), messages
/// on stderr, scores on stdout.
int runEvaluateSegmentation(int argc, char** argv);

/// The command's usage lines, for lps --help.
extern const char* const EvaluateSegmentationUsage;

} // namespace cli
} // namespace lps
