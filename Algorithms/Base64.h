// Base64 (RFC 4648, the alphabet VTK's XML files use) of whole 3-byte groups, for writers of large files.
#pragma once

#include <cstddef>

namespace lps
{

/// The 64 characters, in order.
extern const char Base64Alphabet[65];

/// Encodes `triples` groups of 3 bytes from `in` as 4 characters each at `out` (no padding: the caller encodes a
/// partial last group). `readable` is how many bytes from `in` may be read, at least 3 × triples: the AVX2 path,
/// taken where the CPU has it, reads up to 4 bytes past a group it encodes when they are readable.
void encodeBase64Triples(const unsigned char* in, std::size_t triples, char* out, std::size_t readable);

/// The same with a table, one group at a time, on any CPU (what the AVX2 path is checked against).
void encodeBase64TriplesPortable(const unsigned char* in, std::size_t triples, char* out);

} // namespace lps
