// VTK's messages on the command line: one short "lps: error: ..." line each, no pipeline dumps.
#pragma once

#include <string>

namespace lps
{
namespace cli
{

/// Installs an output window that prints VTK errors and warnings as "lps: error: <message>" on stderr and drops
/// the executive's follow-up "returned failure for request" dumps.
void installCommandLineOutputWindow();

/// The message part of VTK's "ERROR: In file, line N\nclass (0x...): message" text.
std::string shortMessage(const char* text);

} // namespace cli
} // namespace lps
