// The pipeline steps that more than one lps command runs (lps context and match, lps segment and batch), each set
// from the options of its own command, so that every command computes a step the same way.
#pragma once

#include "lpsArguments.h"

#include "vtkLabelSwopSegmentation.h"

#include <vtkSmartPointer.h>

#include <string>
#include <vector>

class vtkPolyData;

namespace lps
{
namespace cli
{

/// The mesh with the point array LPS: the mesh itself when it has one and no signature option asks for another
/// (a pyramid option, or --robust / --paper asking for the other mode, computes it again with a note on stderr;
/// without them the input's LPS serves, whichever mode made it), else the signature
/// computed with the signature options (`levels` > 0 overrides --levels when that is not given). The signature
/// filter warns first when the run would be very long or need more memory than the machine has. nullptr (message on
/// stderr naming `name`) on failure.
vtkSmartPointer<vtkPolyData> withSignature(
  vtkPolyData* mesh, const Arguments& args, const std::string& name, int levels = 0);

/// "lps: wrote PATH (SIZE; what)" on stderr, unless --quiet.
void reportWritten(const std::string& path, const std::string& what);

/// What a mesh file holds, for reportWritten: "N points, M polygons; cell array SegmentId; point arrays LPS (10
/// levels, single precision), Density", every array of the mesh, or a note when the format drops them.
std::string meshContents(vtkPolyData* mesh, const std::string& path);

/// Is the mesh's LPS the robust signature (field data LPSRobust = 1)?
bool hasRobustSignature(vtkPolyData* mesh);

/// Will withSignature(mesh, args, ...) give the robust signature? Known before it is computed, so that options
/// are checked before the work.
bool robustSignatureFor(vtkPolyData* mesh, const Arguments& args);

/// The mesh with its context signature (--rings, default 10): LPS computed first, with the signature options,
/// when the mesh has none. nullptr (message on stderr naming `name`) on failure. With a timer, the signature and
/// the context are its stages.
vtkSmartPointer<vtkPolyData> withContext(
  vtkPolyData* mesh, const Arguments& args, const std::string& name, StageTimer* timer = nullptr);

/// A vtkLabelSwopSegmentation set from the options of lps segment: -n (default 2), --level 15, --rings 3,
/// --density-sigma 0, --exemplars minima|maxima, --merge ward|boundary. Throws UsageError on a bad choice.
vtkSmartPointer<vtkLabelSwopSegmentation> segmentationFilter(const Arguments& args);

/// Writes the .seg file of a segmented mesh: the cell array SegmentId of its polygons, one per line, in the
/// mesh's (the input file's) face order. False (message on stderr) on failure.
bool writeSegmentFile(vtkPolyData* segmented, const std::string& path);

} // namespace cli
} // namespace lps
