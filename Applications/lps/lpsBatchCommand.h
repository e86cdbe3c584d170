// lps batch: the steps of the other commands (signature, context, segment, bestview) over every mesh of a folder,
// resumable, shareable between ranks of mpiexec, with a summary table.
#pragma once

namespace lps
{
namespace cli
{

/// argv[1] is "batch"; returns the process exit code (0 when every mesh is done or skipped, 1 when one failed);
/// throws UsageError (lpsArguments.h) on bad arguments.
int runBatch(int argc, char** argv);

} // namespace cli
} // namespace lps
