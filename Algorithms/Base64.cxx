#include "Base64.h"

#include <array>
#include <cstdint>
#include <cstring>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#define LPS_BASE64_AVX2 1
#endif

namespace lps
{

const char Base64Alphabet[65] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

namespace
{
/// The two characters of every 12-bit value: two lookups per group instead of four.
const std::array<std::array<char, 2>, 4096>& pairs()
{
  static const std::array<std::array<char, 2>, 4096> table = [] {
    std::array<std::array<char, 2>, 4096> t{};
    for (int v = 0; v < 4096; ++v)
    {
      t[v] = { Base64Alphabet[v >> 6], Base64Alphabet[v & 63] };
    }
    return t;
  }();
  return table;
}

#if defined(LPS_BASE64_AVX2)
/// 8 groups (24 bytes) per step, two 128-bit lanes of 4 groups: each group's bytes a b c are spread over a 32-bit
/// word, the four 6-bit fields moved into its four bytes by two multiplies, and each field turned into its character
/// by adding the offset of its range (A–Z, a–z, 0–9, +, /). Returns the groups encoded; the caller does the rest.
__attribute__((target("avx2"))) std::size_t encodeAvx2(
  const unsigned char* in, std::size_t triples, char* out, std::size_t readable)
{
  // Word j of a lane holds (little-endian) b, a, c, b of group j: a 16-bit "ab" below a 16-bit "bc".
  const __m256i spread = _mm256_setr_epi8(
    1, 0, 2, 1, 4, 3, 5, 4, 7, 6, 8, 7, 10, 9, 11, 10, 1, 0, 2, 1, 4, 3, 5, 4, 7, 6, 8, 7, 10, 9, 11, 10);
  // a>>2 (bits 10–15 of "ab") and the middle of "bc" (bits 6–11) shifted down by 10 and 6 ...
  const __m256i highFields = _mm256_set1_epi32(0x0fc0fc00);
  const __m256i highShift = _mm256_set1_epi32(0x04000040);
  // ... and bits 4–9 of "ab", 0–5 of "bc" shifted up by 4 and 8, into bytes 1 and 3.
  const __m256i lowFields = _mm256_set1_epi32(0x003f03f0);
  const __m256i lowShift = _mm256_set1_epi32(0x01000010);
  // Offsets to add: index 0 selects 'a' − 26 (fields 26–51), 1–10 '0' − 52, 11 '+' − 62, 12 '/' − 63, 13 'A'.
  const __m256i offsets = _mm256_setr_epi8(71, -4, -4, -4, -4, -4, -4, -4, -4, -4, -4, -19, -16, 65, 0, 0, 71, -4, -4,
    -4, -4, -4, -4, -4, -4, -4, -4, -19, -16, 65, 0, 0);
  std::size_t t = 0;
  for (; t + 8 <= triples && 3 * t + 28 <= readable; t += 8)
  {
    const unsigned char* from = in + 3 * t;
    const __m128i low = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from));
    const __m128i high = _mm_loadu_si128(reinterpret_cast<const __m128i*>(from + 12));
    const __m256i words = _mm256_shuffle_epi8(_mm256_inserti128_si256(_mm256_castsi128_si256(low), high, 1), spread);
    const __m256i fields = _mm256_or_si256(_mm256_mulhi_epu16(_mm256_and_si256(words, highFields), highShift),
      _mm256_mullo_epi16(_mm256_and_si256(words, lowFields), lowShift));
    __m256i range = _mm256_subs_epu8(fields, _mm256_set1_epi8(51)); // 0 for fields 0–51, 1–12 for 52–63
    range =
      _mm256_or_si256(range, _mm256_and_si256(_mm256_cmpgt_epi8(_mm256_set1_epi8(26), fields), _mm256_set1_epi8(13)));
    const __m256i characters = _mm256_add_epi8(fields, _mm256_shuffle_epi8(offsets, range));
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + 4 * t), characters);
  }
  return t;
}

bool hasAvx2()
{
  static const bool avx2 = [] {
    __builtin_cpu_init(); // in case this runs before libgcc's own initialiser
    return __builtin_cpu_supports("avx2") != 0;
  }();
  return avx2;
}
#endif
} // namespace

void encodeBase64TriplesPortable(const unsigned char* in, std::size_t triples, char* out)
{
  const std::array<std::array<char, 2>, 4096>& pair = pairs();
  for (std::size_t t = 0; t < triples; ++t, in += 3, out += 4)
  {
    const std::uint32_t v = (std::uint32_t(in[0]) << 16) | (std::uint32_t(in[1]) << 8) | in[2];
    std::memcpy(out, pair[v >> 12].data(), 2);
    std::memcpy(out + 2, pair[v & 4095].data(), 2);
  }
}

void encodeBase64Triples(const unsigned char* in, std::size_t triples, char* out, std::size_t readable)
{
  std::size_t done = 0;
#if defined(LPS_BASE64_AVX2)
  if (hasAvx2())
  {
    done = encodeAvx2(in, triples, out, readable);
  }
#else
  (void)readable;
#endif
  encodeBase64TriplesPortable(in + 3 * done, triples - done, out + 4 * done);
}

} // namespace lps
