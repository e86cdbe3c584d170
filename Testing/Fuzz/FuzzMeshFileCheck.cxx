// libFuzzer target for the PLY and STL checks: any byte string must get a verdict, never a crash, a hang or an
// allocation beyond what the input's size allows, and every verdict must keep the header's promises. Build and
// run: `make fuzz` (clang, -fsanitize=fuzzer,address,undefined).
#include "MeshFileCheck.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace
{
void expect(bool condition)
{
  if (!condition)
  {
    __builtin_trap();
  }
}

/// A reason exactly when rejected, on one line of printable ASCII after the quoted name; counts of an accepted
/// file that its size can hold.
void checkVerdict(const lps::MeshFileCheckResult& result, const std::string& name, std::size_t size)
{
  expect(result.ok == result.reason.empty());
  if (!result.ok)
  {
    expect(result.reason.rfind("'" + name + "' ", 0) == 0);
    for (const char c : result.reason)
    {
      expect(static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f);
    }
    return;
  }
  expect(result.vertices >= 0 && result.faces >= 0);
  if (result.format == "binary STL")
  {
    expect(84 + 50 * static_cast<std::uint64_t>(result.faces) == size);
  }
  else if (result.format != "ascii STL")
  {
    // A PLY vertex takes at least 3 bytes (binary) or 6 ("0 0 0\n" less the last newline); a face 4 or 8.
    expect(static_cast<std::uint64_t>(result.vertices) * 3 + static_cast<std::uint64_t>(result.faces) * 4 <= size);
  }
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  checkVerdict(lps::checkPly(bytes, "fuzz.ply"), "fuzz.ply", size);
  checkVerdict(lps::checkStl(bytes, "fuzz.stl"), "fuzz.stl", size);
  return 0;
}
