// libFuzzer target for the OFF parser: any byte string must parse or throw OffFormatError, never crash, hang or
// allocate beyond what the input's size allows. Build and run: `make fuzz` (clang, -fsanitize=fuzzer,address).
#include "OffFormat.h"

#include <cstddef>
#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  try
  {
    const lps::OffMesh mesh = lps::parseOff(std::string_view(reinterpret_cast<const char*>(data), size));
    // Invariants of a successful parse.
    if (mesh.points.size() % 3 != 0 || mesh.faceOffsets.empty() ||
      mesh.faceOffsets.back() != static_cast<std::int64_t>(mesh.faceIndices.size()))
    {
      __builtin_trap();
    }
    for (const std::int64_t index : mesh.faceIndices)
    {
      if (index < 0 || static_cast<std::size_t>(index) >= mesh.points.size() / 3)
      {
        __builtin_trap();
      }
    }
  }
  catch (const lps::OffFormatError&)
  {
  }
  return 0;
}
