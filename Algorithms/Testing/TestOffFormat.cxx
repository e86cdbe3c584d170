#include "OffFormat.h"
#include "WorkerPool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace lps
{
namespace
{

OffMesh parse(const std::string& text)
{
  std::istringstream in(text);
  return parseOff(in);
}

std::string errorOf(const std::string& text, const ParallelFor& parallelFor = serialFor)
{
  try
  {
    parseOff(std::string_view(text), parallelFor);
  }
  catch (const OffFormatError& e)
  {
    return e.what();
  }
  return "";
}

const char* const Square = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n";

TEST(OffFormat, ReadsPlainFiles)
{
  const OffMesh mesh = parse(Square);
  EXPECT_EQ(mesh.points.size(), 12u);
  EXPECT_EQ(mesh.faceOffsets, (std::vector<std::int64_t>{ 0, 3, 6 }));
  EXPECT_EQ(mesh.faceIndices, (std::vector<std::int64_t>{ 0, 1, 2, 0, 2, 3 }));
  EXPECT_EQ(mesh.points[6], 1.0);
  EXPECT_EQ(mesh.vertexColorComponents, 0);
  EXPECT_EQ(mesh.faceColorComponents, 0);
}

TEST(OffFormat, SkipsCommentsBlankLinesAndCarriageReturns)
{
  const std::string text = "# made by hand\r\nOFF # header\r\n\r\n# counts next\r\n4 1 0\r\n0 0 0 # v0\r\n1 0 0\r\n"
                           "1 1 0\r\n\r\n0 1 0\r\n4 0 1 2 3\r\n";
  const OffMesh mesh = parse(text);
  EXPECT_EQ(mesh.points.size(), 12u);
  EXPECT_EQ(mesh.faceOffsets, (std::vector<std::int64_t>{ 0, 4 }));
}

TEST(OffFormat, CountsOnTheHeaderLineAndNoHeader)
{
  EXPECT_EQ(parse("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").faceIndices.size(), 3u);
  EXPECT_EQ(parse("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").faceIndices.size(), 3u);
}

TEST(OffFormat, ReadsCoffColoursAndFaceColours)
{
  const OffMesh mesh = parse("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                             "3 0 1 2 0.5 0.5 0.5\n");
  EXPECT_EQ(mesh.vertexColorComponents, 4);
  EXPECT_EQ(mesh.vertexColors.size(), 12u);
  EXPECT_EQ(mesh.vertexColors[5], 255.0f);
  EXPECT_EQ(mesh.faceColorComponents, 3);
  EXPECT_EQ(mesh.faceColors, (std::vector<float>{ 0.5f, 0.5f, 0.5f }));
  const OffMesh normals = parse("NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(normals.points.size(), 9u);
  EXPECT_EQ(normals.vertexColorComponents, 0);
}

TEST(OffFormat, RejectsTruncatedAndLyingFiles)
{
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n").find("counts"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n# long enough for the size check: 4 * 6 + 2 * 8 bytes\n4 2 0\n0 0 0\n1 0 0\n")
              .find("after 2 of 4 vertices"),
    std::string::npos);
  EXPECT_NE(errorOf("OFF\n4 3 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n# padding\n").find("after 2 of 3 faces"),
    std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n").find("vertex 7"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n").find("vertex -1"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n").find("declares 4 corners"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n").find("corners"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n-3 1 0\n").find("negative"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n").find("'x' is not a number"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n3 1 0\n0 0\n# padding for the size check\n").find("3 coordinates"), std::string::npos);
  EXPECT_NE(errorOf("4OFF\n3 1 0\n").find("not supported"), std::string::npos);
  EXPECT_NE(errorOf("PLY\n3 1 0\n").find("header keyword"), std::string::npos);
  EXPECT_NE(errorOf("\x7f\x45\x4c\x46\x02\x01\x01\n").find("header keyword"), std::string::npos);
}

TEST(OffFormat, SectionsParsedSideBySideGiveTheSerialMeshAndTheFirstErrorInFileOrder)
{
  const ParallelFor pooled = [](std::size_t n, const RangeBody& body) { sharedWorkerPool(2)->run(n, body); };
  for (const std::string text : { std::string(Square),
         std::string("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                     "0 1 0 0 0 255 255\n3 0 1 2 0.5 0.5 0.5\n") })
  {
    const OffMesh serial = parseOff(std::string_view(text));
    const OffMesh sideBySide = parseOff(std::string_view(text), pooled);
    EXPECT_EQ(sideBySide.points, serial.points);
    EXPECT_EQ(sideBySide.faceOffsets, serial.faceOffsets);
    EXPECT_EQ(sideBySide.faceIndices, serial.faceIndices);
    EXPECT_EQ(sideBySide.vertexColors, serial.vertexColors);
    EXPECT_EQ(sideBySide.faceColors, serial.faceColors);
  }
  // A bad vertex (line 5) and a bad face (line 7): the vertex's error, on both runners; the face's alone otherwise.
  const std::string both = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 y 0\n# faces\n3 0 1 9\n";
  const std::string face = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n# faces\n3 0 1 9\n";
  for (const ParallelFor& runner : { ParallelFor(serialFor), pooled })
  {
    EXPECT_EQ(errorOf(both, runner), "OFF line 5: 'y' is not a number (vertex 2)");
    EXPECT_EQ(errorOf(face, runner), "OFF line 7: face 0 refers to vertex 9, outside [0, 3)");
    EXPECT_NE(errorOf("OFF\n# long enough for the size check: 4 * 6 + 2 * 8 bytes\n4 2 0\n0 0 0\n1 0 0\n", runner)
                .find("after 2 of 4 vertices"),
      std::string::npos);
  }
}

TEST(OffFormat, HugeDeclaredCountsFailFastWithoutAllocating)
{
  EXPECT_NE(errorOf("OFF\n2147483647 2147483647 0\n0 0 0\n").find("more than a file"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n100 0 0\n0 0 0\n").find("more than a file of"), std::string::npos);
  EXPECT_NE(errorOf("OFF\n2147483648 1 0\n").find("exceed"), std::string::npos);
  EXPECT_NE(parseOff(std::string_view("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n")).faceIndices.size(), 0u);
}

TEST(OffFormat, FuzzerFindingsStayFixed)
{
  // Every input the fuzzer crashed on (Testing/Fuzz/regressions) now parses or is rejected cleanly.
  const std::filesystem::path dir = std::filesystem::path(LPS_FUZZ_REGRESSIONS);
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
  {
    std::ifstream in(entry.path(), std::ios::binary);
    try
    {
      parseOff(in);
    }
    catch (const OffFormatError&)
    {
    }
    ++inputs;
  }
  EXPECT_GE(inputs, 1);
  // The first finding: a short STCOFF vertex line made the colour column count wrap around.
  EXPECT_NE(errorOf("STCOFF 1 0\n0 0 0 3\n").find("colour"), std::string::npos);
}

} // namespace
} // namespace lps
