// A fast writer of standard .vtp files (inline binary data: base64, uncompressed, UInt64 headers), behind
// vtkFastXMLPolyDataWriter.
//
// vtkXMLPolyDataWriter spends most of its time in its byte-at-a-time base64 stream: 2.7 s (LZ4) to 14.6 s (zlib)
// for a 1M-vertex, 30-level signature. This writer encodes whole blocks (AVX2 where the CPU has it) and writes them
// in 4 MiB chunks, on Linux a large file with direct I/O while the disk takes it fast (see DirectWrites in the
// .cxx); elsewhere, or when asked for the portable path, through a C stream. It handles
// polydata whose arrays are all numeric vtkDataArrays in VTK's standard memory layout; for anything else (string
// arrays, say) it declines and the caller uses vtkXMLPolyDataWriter. Each array's data sits inside its DataArray
// element (format="binary"), not in an <AppendedData> section: VTK 9.1-9.2.6 (ParaView 5.11) cannot read appended
// data, raw or base64, under Debian 12's current libexpat (2.5.0-1+deb12u2 and later), and reads inline data under
// every version. An existing regular file of ours is replaced by a file written beside it and renamed into place
// when complete, so that a failed write leaves it whole (Linux; the portable path, the other formats, and
// vtkXMLPolyDataWriter where this writer declines, overwrite in place).
#pragma once

#include <vtkSmartPointer.h>

#include <functional>
#include <string>

class vtkDataArray;
class vtkPolyData;

namespace lps
{
namespace adapters
{

enum class FastWrite
{
  Written,
  Unsupported, ///< the mesh holds an array this writer does not handle; nothing was written
  Failed       ///< the file could not be written; error says why
};

/// Which double-precision point and cell arrays are written as Float32 (none when empty).
using SinglePrecision = std::function<bool(vtkDataArray*)>;

/// The mesh with its double descriptor arrays (vtkFastXMLPolyDataWriter::IsDescriptorArray) as float copies, for
/// the writers that cannot narrow as they write (vtkXMLPolyDataWriter, the legacy .vtk writer).
vtkSmartPointer<vtkPolyData> withFloatDescriptors(vtkPolyData* mesh);

/// portable: a C stream written in place, no direct I/O (what every platform has; the only path off Linux).
FastWrite writeVTPFast(vtkPolyData* mesh, const std::string& path, std::string& error,
  const SinglePrecision& single = {}, bool portable = false);

} // namespace adapters
} // namespace lps
