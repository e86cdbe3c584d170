// The commands of lps whose whole work is one pipeline (read, filter, write): one file each, lps<Name>Command.cxx.
// Each run function takes argv with argv[1] the command's name and returns the exit code (0 ok, 1 failure); it
// throws UsageError (lpsArguments.h) on bad arguments and HelpRequested on --help.
#pragma once

namespace lps
{
namespace cli
{

/// The option tables of the commands lps batch runs as steps (it takes their options from them).
struct CommandSpec;
const CommandSpec& contextCommand();
const CommandSpec& segmentCommand();

int runSignature(int argc, char** argv);
int runContext(int argc, char** argv);
int runMatch(int argc, char** argv);
int runSegment(int argc, char** argv);
int runRender(int argc, char** argv);
int runHks(int argc, char** argv);
int runWks(int argc, char** argv);

} // namespace cli
} // namespace lps
