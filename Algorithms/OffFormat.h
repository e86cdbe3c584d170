// Parser for the Object File Format (OFF) meshes of the Princeton, TOSCA and CGAL collections.
//
// Accepted: an optional header keyword [ST][C][N]OFF (texture, colour and normal columns are read past; vertex
// colours are kept), the counts "nv nf ne" on the header line or the next one, then nv vertex lines and nf face
// lines "k i1 .. ik [r g b [a]]". '#' starts a comment; blank lines, CR LF line endings are fine.
// Rejected with a message naming the line: 4OFF/nOFF (not 3D), negative or absurd counts, missing or malformed
// numbers, truncated files, faces with < 3 corners or out-of-range indices.
#pragma once

#include "Types.h"

#include <cstdint>
#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace lps
{

struct OffMesh
{
  std::vector<double> points;            ///< 3 per vertex
  std::vector<std::int64_t> faceOffsets; ///< face f: faceIndices[faceOffsets[f] .. faceOffsets[f+1])
  std::vector<std::int64_t> faceIndices;
  int vertexColorComponents = 0;   ///< 0, 3 or 4
  std::vector<float> vertexColors; ///< as written in the file (0..1 or 0..255)
  int faceColorComponents = 0;     ///< 0, 3 or 4; set only when every face carries the same count
  std::vector<float> faceColors;
};

/// Thrown for a malformed file; what() names the line and the problem.
struct OffFormatError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// Parses OFF text held in memory (e.g. a memory-mapped file). Declared counts that the text's size could not hold
/// are rejected before anything is allocated, so a file that lies about its counts cannot make the parser
/// allocate more than its own size allows. The vertex and the face lines may be parsed side by side on parallelFor.
OffMesh parseOff(std::string_view text, const ParallelFor& parallelFor = serialFor);

/// Parses an OFF stream (read whole, then parsed as text).
OffMesh parseOff(std::istream& in, const ParallelFor& parallelFor = serialFor);

} // namespace lps
