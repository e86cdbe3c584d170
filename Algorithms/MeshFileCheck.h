// Checks of PLY and STL files before VTK's readers see them: complete, consistent, and within what the readers
// can take. VTK 9.2's vtkPLYReader trusts the header's counts and the file's indices (a truncated binary PLY aborts
// the process in free(), a text file named .ply crashes it), and vtkSTLReader reads a cut binary STL up to its end
// without a word. A check walks the bytes the reader would read, once, and allocates nothing per element; the first
// problem comes back as one line that names the file, says what is wrong and what to do.
//
// PLY, format ascii, binary_little_endian or binary_big_endian 1.0:
// - header: the lines ply, format, element NAME COUNT, property TYPE NAME, property list TYPE TYPE NAME, comment,
//   obj_info, end_header; the types char uchar short ushort int uint float double and int8 .. float64; integer
//   list counts; counts of at most 2^31-1 (the reader counts in int); lines of at most 4,000 characters (it reads
//   lines into 4,096-byte buffers);
// - what vtkPLYReader needs: a vertex element with x, y and z; a face element, when there is one, after it with a
//   vertex_indices (or vertex_index) list of an integer type; no other element before the last of the two (the
//   reader reads only those two, in file order, so another element's data there would be read as faces or
//   vertices); the properties the reader asks for with the shape it asks for (x is a number, texcoord a list);
// - data: binary, the exact size for elements of fixed-size properties and every list count walked (never past
//   the end, never negative); ascii, one line per element with exactly the numbers its properties take, each a
//   number in the range of its type; nothing but blanks after the last element;
// - faces: 3 to 255 corners (the reader keeps the count in a byte), indices in [0, vertices).
// STL: binary when vtkSTLReader takes it for binary (5% or more of its first 256 bytes are not text), and then
// exactly 84 + 50 n bytes for the n triangles its header declares; else ASCII: solid, then facets of facet,
// outer loop, three vertex lines of three numbers, endloop, endfacet, then endsolid (several solids are fine),
// lines of at most 254 characters (the reader's line buffer).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace lps
{

/// The verdict of a check.
struct MeshFileCheckResult
{
  bool ok = false;
  std::string reason;        ///< when !ok: one line, the quoted name first; the file's unprintable bytes as \xNN
  std::string format;        ///< "ascii PLY", "binary_little_endian PLY", "binary STL", ...; empty if not recognised
  std::int64_t vertices = 0; ///< PLY: the vertex count; STL: 3 per triangle (before the reader merges them)
  std::int64_t faces = 0;    ///< PLY: the face count; STL: the triangle count
};

/// Checks a PLY file held in memory.
/// Inputs:  bytes  the whole file: its size is bytes.size() (e.g. a read or memory-mapped file, a fuzzer's input)
///          name   the file's name as the reason quotes it
/// Output:  ok, the format and the counts; or the reason, e.g. "'t.ply' is truncated: its header declares 2,930
///          vertices and 5,856 faces, at least 117,432 bytes, but the file has 3,000 bytes; ..."
/// Throws:  std::bad_alloc only; any content, however large its counts, gives a verdict
MeshFileCheckResult checkPly(std::string_view bytes, const std::string& name);

/// Checks an STL file (binary or ASCII) held in memory; inputs, output and throws as checkPly.
MeshFileCheckResult checkStl(std::string_view bytes, const std::string& name);

/// A file name's extension, dot included, in lower case ("" when it has none): "a/B.PLY" gives ".ply".
std::string lowerExtension(const std::string& name);

/// Whether a file name calls for one of the checks: a .ply or .stl extension, in any case.
bool hasMeshFileCheck(const std::string& name);

/// Reads the file at path whole and checks it by its extension (checkPly or checkStl; other extensions are ok).
/// Throws:  std::bad_alloc only; a file that cannot be read gives !ok with the reason
MeshFileCheckResult checkMeshFile(const std::string& path);

} // namespace lps
