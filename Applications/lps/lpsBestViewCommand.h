// lps bestview: best-view selection (vtkBestViewSelector) on a mesh, the chosen view rendered coloured by f.
// The selector set-up, the picture and the JSON are also steps of lps batch.
#pragma once

#include "lpsArguments.h"

#include "vtkBestViewSelector.h"

#include <vtkSmartPointer.h>

#include <string>

namespace lps
{
namespace cli
{

/// Its option table (lps batch takes the bestview step's options from it).
const CommandSpec& bestViewCommand();

/// argv[1] is "bestview"; returns the process exit code (0 ok, 1 failure); throws UsageError (lpsArguments.h) on
/// bad arguments. Prints the camera and U on stdout.
int runBestView(int argc, char** argv);

/// A vtkBestViewSelector set from the options of lps bestview: --function level|ranksum|array (default level),
/// --level 1, --array NAME (needed by --function array), --component 0, --views 42, --exhaustive, --size 512,
/// --view-angle 30, --tolerance 0.5. Throws UsageError on a bad choice.
vtkSmartPointer<vtkBestViewSelector> bestViewSelector(const Arguments& args);

/// Renders the best view of an updated selector, coloured by f, with the selector's camera, to a PNG of
/// 1.5 × ImageSize by ImageSize pixels (room for the scalar bar); false (message on stderr) on failure.
bool renderBestView(vtkBestViewSelector* selector, const std::string& pngPath);

/// The members of the best view's camera as JSON: "position": [x, y, z], "focal_point": [...], "up": [...].
std::string bestViewCamera(vtkBestViewSelector* selector);

/// The JSON document lps bestview --json writes: the camera, view angle, U, views evaluated and search seconds.
std::string bestViewJson(vtkBestViewSelector* selector);

} // namespace cli
} // namespace lps
