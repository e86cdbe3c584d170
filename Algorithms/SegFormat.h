// The .seg files of the Princeton Segmentation Benchmark (Chen, Golovinskiy, Funkhouser, SIGGRAPH 2009): one
// segment id per line, line i labelling face i in the face order of the mesh file it belongs to.
//
// Accepted: non-negative decimal integers (a leading '+' is fine), blanks and a CR around them, blank lines at the
// end of the file. Rejected with a message naming the line: anything that is not a single integer, negative ids,
// ids above 2^31-1, blank lines followed by more ids (they would shift every later face), and a face count that
// differs from the expected one when one is given.
#pragma once

#include <cstdint>
#include <istream>
#include <ostream>
#include <stdexcept>
#include <string_view>
#include <vector>

namespace lps
{

/// Thrown for a malformed .seg file; what() names the line and the problem.
struct SegFormatError : std::invalid_argument
{
  using std::invalid_argument::invalid_argument;
};

/// Parses .seg text held in memory.
/// Inputs:  text           the file's contents
///          expectedFaces  the mesh's face count, or −1 to accept any count
/// Output:  one segment id per face, in file order
std::vector<std::int32_t> parseSeg(std::string_view text, std::int64_t expectedFaces = -1);

/// Parses a .seg stream (read whole, then parsed as text).
std::vector<std::int32_t> parseSeg(std::istream& in, std::int64_t expectedFaces = -1);

/// Writes one id per line ('\n' endings). Throws std::invalid_argument for a negative id, which no reader accepts.
void writeSeg(std::ostream& out, const std::vector<std::int32_t>& labels);

} // namespace lps
