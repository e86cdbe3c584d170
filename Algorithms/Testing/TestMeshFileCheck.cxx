#include "MeshFileCheck.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace lps
{
namespace
{

const char* const TetrahedronVertices = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
const char* const TetrahedronFaces = "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3\n";

/// Every verdict, good or bad, keeps the promises of the header: a reason exactly when rejected, on one line of
/// printable ASCII that starts with the quoted name.
void expectWellFormed(const MeshFileCheckResult& result, const std::string& name)
{
  EXPECT_EQ(result.ok, result.reason.empty()) << result.reason;
  if (!result.ok)
  {
    EXPECT_EQ(result.reason.rfind("'" + name + "' ", 0), 0u) << result.reason;
    EXPECT_TRUE(std::all_of(result.reason.begin(), result.reason.end(),
      [](char c) { return static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f; }))
      << result.reason;
  }
}

MeshFileCheckResult ply(const std::string& bytes)
{
  const MeshFileCheckResult result = checkPly(bytes, "t.ply");
  expectWellFormed(result, "t.ply");
  return result;
}

MeshFileCheckResult stl(const std::string& bytes)
{
  const MeshFileCheckResult result = checkStl(bytes, "t.stl");
  expectWellFormed(result, "t.stl");
  return result;
}

/// The reason a PLY is rejected ("" when it is accepted).
std::string plyReason(const std::string& bytes)
{
  return ply(bytes).reason;
}

std::string stlReason(const std::string& bytes)
{
  return stl(bytes).reason;
}

bool contains(const std::string& text, const std::string& part)
{
  return text.find(part) != std::string::npos;
}

std::string asciiPly(const std::string& vertexCount, const std::string& faceCount, const std::string& data)
{
  return "ply\nformat ascii 1.0\nelement vertex " + vertexCount +
    "\nproperty float x\nproperty float y\nproperty float z\nelement face " + faceCount +
    "\nproperty list uchar int vertex_indices\nend_header\n" + data;
}

std::string asciiTetrahedron()
{
  return asciiPly("4", "4", std::string(TetrahedronVertices) + TetrahedronFaces);
}

template<typename T>
void put(std::string& out, T value, bool bigEndian)
{
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  const bool hostIsLittle = *reinterpret_cast<const unsigned char*>(&one) == 1;
  if (bigEndian == hostIsLittle)
  {
    std::reverse(bytes, bytes + sizeof(T));
  }
  out.append(bytes, sizeof(T));
}

std::string binaryPlyHeader(bool bigEndian, int vertices, int faces, const std::string& listTypes = "uchar int")
{
  return std::string("ply\nformat ") + (bigEndian ? "binary_big_endian" : "binary_little_endian") +
    " 1.0\ncomment made by the test\nelement vertex " + std::to_string(vertices) +
    "\nproperty float x\nproperty float y\nproperty float z\nelement face " + std::to_string(faces) +
    "\nproperty list " + listTypes + " vertex_indices\nend_header\n";
}

/// The tetrahedron as a binary PLY; faces[f] lists face f's corners.
std::string binaryPly(bool bigEndian,
  const std::vector<std::vector<std::int32_t>>& faces = { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } })
{
  std::string bytes = binaryPlyHeader(bigEndian, 4, static_cast<int>(faces.size()));
  const float points[4][3] = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } };
  for (const auto& point : points)
  {
    for (const float coordinate : point)
    {
      put(bytes, coordinate, bigEndian);
    }
  }
  for (const auto& face : faces)
  {
    bytes += static_cast<char>(face.size());
    for (const std::int32_t corner : face)
    {
      put(bytes, corner, bigEndian);
    }
  }
  return bytes;
}

std::string binaryStl(int triangles, const std::string& headerText = "")
{
  std::string bytes(80, '\0');
  bytes.replace(0, headerText.size(), headerText);
  put(bytes, static_cast<std::uint32_t>(triangles), false);
  for (int t = 0; t < triangles; ++t)
  {
    const float values[12] = { 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, static_cast<float>(t + 1), 0 };
    for (const float value : values)
    {
      put(bytes, value, false);
    }
    bytes += std::string(2, '\0');
  }
  return bytes;
}

const char* const AsciiStlFacet = "  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex 1 0 0\n"
                                  "      vertex 0 1 0\n    endloop\n  endfacet\n";

std::string asciiStl(int facets)
{
  std::string text = "solid test\n";
  for (int f = 0; f < facets; ++f)
  {
    text += AsciiStlFacet;
  }
  return text + "endsolid test\n";
}

// ------------------------------------------------------------------------------------------------ PLY, accepted

TEST(MeshFileCheck, AcceptsAGoodAsciiPly)
{
  const MeshFileCheckResult result = ply(asciiTetrahedron());
  EXPECT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.format, "ascii PLY");
  EXPECT_EQ(result.vertices, 4);
  EXPECT_EQ(result.faces, 4);
}

TEST(MeshFileCheck, AcceptsAsciiPlyVariantsTheReaderTakes)
{
  // CRLF, tabs, comments and obj_info, no final newline, blank lines at the end, colours, an element after the
  // faces, vertex_index for vertex_indices, a leading '+', exponents.
  std::string crlf = asciiTetrahedron();
  for (std::size_t at = crlf.find('\n'); at != std::string::npos; at = crlf.find('\n', at + 2))
  {
    crlf.insert(at, "\r");
  }
  EXPECT_EQ(plyReason(crlf), "");
  EXPECT_EQ(plyReason(asciiPly("4", "4", "0\t0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1 2 3")), "");
  EXPECT_EQ(plyReason(asciiTetrahedron() + "\n\n  \n"), "");
  EXPECT_EQ(plyReason("ply\nformat ascii 1.0\ncomment a\nobj_info b\nelement vertex 3\nproperty double x\n"
                      "property double y\nproperty double z\nproperty uchar red\nproperty uchar green\n"
                      "property uchar blue\nelement face 1\nproperty list uint8 int32 vertex_index\n"
                      "property uchar intensity\nelement edge 1\nproperty int vertex1\nproperty int vertex2\n"
                      "end_header\n+1e-3 0 0 255 0 0\n1 0 0 0 255 0\n0 1.5E2 0 0 0 255\n3 0 1 2 7\n0 1\n"),
    "");
  // Points only (no face element) and an empty mesh are for the filters to judge.
  EXPECT_EQ(plyReason(asciiPly("4", "0", TetrahedronVertices)), "");
  const MeshFileCheckResult pointsOnly = ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                                             "property float y\nproperty float z\nend_header\n1 2 3\n");
  EXPECT_TRUE(pointsOnly.ok) << pointsOnly.reason;
  EXPECT_EQ(pointsOnly.faces, 0);
}

TEST(MeshFileCheck, AcceptsGoodBinaryPlyOfBothByteOrders)
{
  for (const bool bigEndian : { false, true })
  {
    const MeshFileCheckResult result = ply(binaryPly(bigEndian));
    EXPECT_TRUE(result.ok) << result.reason;
    EXPECT_EQ(result.format, bigEndian ? "binary_big_endian PLY" : "binary_little_endian PLY");
    EXPECT_EQ(result.vertices, 4);
    EXPECT_EQ(result.faces, 4);
  }
  // A polygon of 255 corners is the most the reader keeps.
  std::vector<std::int32_t> polygon(255);
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    polygon[i] = static_cast<std::int32_t>(i % 4);
  }
  EXPECT_EQ(plyReason(binaryPly(false, { polygon })), "");
}

TEST(MeshFileCheck, AcceptsTheBundledBinaryPlyAndNamesItsTruncation)
{
  std::ifstream in(std::filesystem::path(LPS_TEST_DATA) / "bob_small.ply", std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string bytes = text.str();
  ASSERT_EQ(bytes.size(), 9698u);
  const MeshFileCheckResult result = checkPly(bytes, "bob_small.ply");
  EXPECT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.vertices, 250);
  EXPECT_EQ(result.faces, 500);
  EXPECT_EQ(checkPly(bytes.substr(0, 3000), "bob_small.ply").reason,
    "'bob_small.ply' is truncated: its header declares 250 vertices and 500 faces, at least 9,698 bytes, but the "
    "file has 3,000 bytes; export or copy it again");
  // Cut after the header's minimum: the walk through the faces finds where.
  // The last byte made the top byte of the last corner: the walk through the faces finds it.
  EXPECT_TRUE(contains(checkPly(bytes.substr(0, 9697) + "\x7f", "bob_small.ply").reason,
    "'bob_small.ply' has a face corner outside its vertices: face 499 refers to vertex 21"));
}

// ------------------------------------------------------------------------------------------------ PLY, truncated

TEST(MeshFileCheck, EveryCutOfABinaryPlyIsTruncated)
{
  for (const bool bigEndian : { false, true })
  {
    const std::string bytes = binaryPly(bigEndian);
    for (std::size_t size = 3; size < bytes.size(); ++size)
    {
      EXPECT_TRUE(contains(plyReason(bytes.substr(0, size)), "is truncated")) << size;
    }
  }
  const std::string header = binaryPlyHeader(false, 4, 4);
  EXPECT_EQ(plyReason(binaryPly(false).substr(0, header.size() + 10)),
    "'t.ply' is truncated: its header declares 4 vertices and 4 faces, at least " +
      std::to_string(header.size() + 48 + 52) + " bytes, but the file has " + std::to_string(header.size() + 10) +
      " bytes; export or copy it again");
  // With a polygon the minimum is met, and the walk through the lists finds the cut.
  const std::string polygon = binaryPly(false, { { 0, 1, 2, 3 }, { 0, 1, 3 }, { 0, 2, 3 }, { 1, 2, 3 } });
  EXPECT_EQ(plyReason(polygon.substr(0, polygon.size() - 4)),
    "'t.ply' is truncated: the file ends after 3 of the 4 faces its header declares (it has " +
      std::to_string(polygon.size() - 4) + " bytes); export or copy it again");
}

TEST(MeshFileCheck, EveryCutOfAnAsciiPlyBeforeItsLastLineIsTruncated)
{
  const std::string text = asciiTetrahedron();
  const std::size_t lastLine = text.rfind('\n', text.size() - 2) + 1;
  for (std::size_t size = 3; size < lastLine; ++size)
  {
    EXPECT_TRUE(contains(plyReason(text.substr(0, size)), "is truncated")) << size << ": " << text.substr(0, size);
  }
  EXPECT_EQ(plyReason(asciiPly("4", "4", TetrahedronVertices)),
    "'t.ply' is truncated: the file ends after 0 of the 4 faces its header declares (it has " +
      std::to_string(asciiPly("4", "4", TetrahedronVertices).size()) + " bytes); export or copy it again");
  const std::string lastFaceCut = std::string(TetrahedronVertices) + "3 0 1 2\n3 0 1 3\n3 0 2 3\n3 1";
  EXPECT_TRUE(contains(plyReason(asciiPly("4", "4", lastFaceCut)),
    "is truncated: the file ends inside line 17 (face 3 of the 4 faces its header declares)"));
}

// ------------------------------------------------------------------------------------------------ PLY, not PLY

TEST(MeshFileCheck, ATextFileNamedPlyIsNotAPly)
{
  EXPECT_EQ(plyReason("just some notes\nabout a mesh\n"),
    "'t.ply' is not a PLY file: its first line is 'just some notes', not 'ply'; give it the extension of its real "
    "format, or export the mesh as PLY again");
  EXPECT_TRUE(contains(plyReason("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "its first line is 'OFF'"));
  EXPECT_TRUE(contains(plyReason(std::string("\x89PNG\r\n\x1a\n\0\0", 10)), "'\\x89PNG'"));
  EXPECT_TRUE(contains(plyReason("plyx\n"), "is not a PLY file"));
  EXPECT_EQ(plyReason(""), "'t.ply' is empty; export or copy it again");
}

TEST(MeshFileCheck, AHeaderWithoutEndHeaderIsRejected)
{
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n";
  EXPECT_EQ(plyReason(header),
    "'t.ply' is truncated: the file ends inside its PLY header, before an end_header line; export or copy it again");
  // Binary data where the header should go on: read as header lines, it is no keyword.
  const std::string data = binaryPly(false);
  const std::string withoutEnd =
    "ply\nformat binary_little_endian 1.0\nelement vertex 4\n" + data.substr(data.find("end_header\n") + 11);
  EXPECT_TRUE(contains(plyReason(withoutEnd), "is the end_header line missing?")) << plyReason(withoutEnd);
}

TEST(MeshFileCheck, AbsurdCountsAreRejectedWithoutOverflow)
{
  EXPECT_EQ(plyReason(asciiPly("99999999999999", "4", TetrahedronVertices)),
    "'t.ply' declares 99,999,999,999,999 vertices (header line 3), more than the 2,147,483,647 VTK's PLY reader can "
    "count: the header is corrupt; export or copy it again");
  EXPECT_TRUE(contains(plyReason(asciiPly("4", "99999999999999999999999999", TetrahedronVertices)),
    "declares 99999999999999999999999999 faces"));
  EXPECT_TRUE(contains(plyReason(asciiPly("2147483648", "1", TetrahedronVertices)), "2,147,483,648 vertices"));
  // The largest counts the reader takes, in a small file: the size says no before anything is walked.
  const std::string huge = binaryPlyHeader(false, 2147483647, 2147483647) + "0123456789";
  EXPECT_TRUE(contains(plyReason(huge),
    "is truncated: its header declares 2,147,483,647 vertices and 2,147,483,647 faces, at least 53,687,091,"))
    << plyReason(huge);
  // A list count beyond int, a negative one, and a count of another element than vertex and face.
  std::string bytes = binaryPlyHeader(false, 4, 1, "uint int");
  for (int i = 0; i < 12; ++i)
  {
    put(bytes, 0.0f, false);
  }
  put(bytes, std::uint32_t(4000000000u), false);
  EXPECT_TRUE(contains(plyReason(bytes + std::string(64, '\0')), "has a list of 4,000,000,000 items"));
  std::string negative = binaryPlyHeader(false, 4, 1, "int int");
  for (int i = 0; i < 12; ++i)
  {
    put(negative, 0.0f, false);
  }
  put(negative, std::int32_t(-3), false);
  EXPECT_TRUE(contains(plyReason(negative + std::string(64, '\0')), "has a list with a negative count (-3 items"));
  EXPECT_TRUE(contains(plyReason("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                 "property float z\nelement edge 4294967296\nproperty int a\nend_header\n"),
    "declares 4,294,967,296 'edge' elements"));
}

TEST(MeshFileCheck, FacesNeedThreeTo255CornersWithinTheVertices)
{
  EXPECT_EQ(plyReason(binaryPly(false, { { 0, 1, 2 }, { 0, 1, 4 } })),
    "'t.ply' has a face corner outside its vertices: face 1 refers to vertex 4, outside [0, 4): the file is "
    "corrupt; export or copy it again");
  EXPECT_TRUE(contains(plyReason(binaryPly(true, { { 0, -1, 2 } })), "face 0 refers to vertex -1, outside [0, 4)"));
  EXPECT_TRUE(contains(plyReason(asciiPly("4", "1", std::string(TetrahedronVertices) + "3 0 1 9\n")),
    "face 0 refers to vertex 9, outside [0, 4)"));
  // (Padded: the size check, which counts 3 corners a face, would call the file truncated first.)
  EXPECT_TRUE(contains(plyReason(binaryPly(false, { { 0, 1, 2 }, { 0, 1 } }) + std::string(8, '\0')),
    "has a face of 2 corners (face 1); a face needs at least 3"));
  std::string wide = "4";
  for (int i = 0; i < 256; ++i)
  {
    wide += " " + std::to_string(i % 4);
  }
  const std::string wideFile =
    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list ushort int vertex_indices\nend_header\n" +
    std::string(TetrahedronVertices) + "256" + wide.substr(1) + "\n";
  EXPECT_TRUE(contains(plyReason(wideFile), "has a face of 256 corners (face 0); VTK's PLY reader takes at most 255"))
    << plyReason(wideFile);
}

TEST(MeshFileCheck, WhatVtkPlyReaderReliesOnIsChecked)
{
  const std::string vertexXYZ = "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n";
  const std::string faces = "element face 4\nproperty list uchar int vertex_indices\n";
  const std::string data = std::string(TetrahedronVertices) + TetrahedronFaces;
  const auto file = [&](const std::string& elements, const std::string& body) {
    return "ply\nformat ascii 1.0\n" + elements + "end_header\n" + body;
  };
  EXPECT_TRUE(contains(plyReason(file("element point 4\nproperty float x\n", "0\n0\n0\n0\n")),
    "has no vertex element; VTK's PLY reader needs one with the properties x, y and z"));
  EXPECT_TRUE(contains(plyReason(file("element vertex 1\nproperty float x\nproperty float y\n", "0 0\n")),
    "has no property 'z' in its vertex element"));
  EXPECT_TRUE(contains(plyReason(file(faces + vertexXYZ, std::string(TetrahedronFaces) + TetrahedronVertices)),
    "has its face element before its vertex element"));
  EXPECT_TRUE(contains(plyReason(file(vertexXYZ + "element edge 1\nproperty int a\n" + faces,
                         std::string(TetrahedronVertices) + "7\n" + TetrahedronFaces)),
    "has the element 'edge' before its face element"));
  EXPECT_EQ(plyReason(file(vertexXYZ + faces + "element edge 1\nproperty int a\n", data + "7\n")), "");
  EXPECT_TRUE(contains(plyReason(file("element vertex 1\nproperty list uchar float x\nproperty float y\n"
                                      "property float z\n",
                         "1 0 0 0\n")),
    "has the property 'x' of its vertex element as a list, but VTK's PLY reader reads it as one number"));
  EXPECT_TRUE(contains(plyReason(file(vertexXYZ + "element face 1\nproperty int vertex_indices\n",
                         std::string(TetrahedronVertices) + "0\n")),
    "has the property 'vertex_indices' of its face element as a single number"));
  EXPECT_TRUE(contains(plyReason(file(vertexXYZ + "element face 1\nproperty list uchar int corners\n",
                         std::string(TetrahedronVertices) + "3 0 1 2\n")),
    "has no vertex_indices list in its face element"));
  EXPECT_TRUE(contains(plyReason(file(vertexXYZ + "element face 1\nproperty list uchar float vertex_indices\n",
                         std::string(TetrahedronVertices) + "3 0 1 2\n")),
    "vertex indices need an integer type"));
  // vtkPLY overwrites the first "vertex_index" of a header line with "vertex_indices", ending the line there: the
  // check reads the header the same way.
  EXPECT_TRUE(contains(plyReason(file(vertexXYZ + "element vertex_index_list 1\nproperty int a\n" + faces,
                         std::string(TetrahedronVertices) + "7\n" + TetrahedronFaces)),
    "line 7: 'element' takes a name and a count"));
  EXPECT_EQ(plyReason(file(vertexXYZ + "element face 4\nproperty list uchar int vertex_indexes\n", data)), "");
}

TEST(MeshFileCheck, BrokenHeaderLinesNameTheLine)
{
  const auto header = [](const std::string& lines) { return plyReason("ply\n" + lines + "end_header\n"); };
  const std::string format = "format ascii 1.0\n";
  const std::string vertex = "element vertex 0\nproperty float x\nproperty float y\nproperty float z\n";
  EXPECT_EQ(header(format + "colour red\n" + vertex),
    "'t.ply' has a broken PLY header: line 3: 'colour' is not a PLY header keyword (ply, format, element, property, "
    "comment, obj_info, end_header); export the mesh again");
  EXPECT_TRUE(contains(header(format + "\n" + vertex), "line 3: blank"));
  EXPECT_TRUE(contains(header(format + "property float x\n" + vertex), "line 3: a property before any element"));
  EXPECT_TRUE(contains(header(format + vertex + "property flt w\n"), "line 7: unknown type 'flt' of property 'w'"));
  EXPECT_TRUE(contains(header(format + vertex + "property list float int w\n"),
    "the count of list 'w' is of type 'float'; a list's count needs an integer type"));
  EXPECT_TRUE(contains(header(format + vertex + "property list uchar int\n"), "'property' takes a type and a name"));
  EXPECT_TRUE(contains(header("format binary 1.0\n" + vertex), "unknown format 'binary'"));
  EXPECT_TRUE(contains(header("format ascii 2.0\n" + vertex), "PLY version '2.0'; VTK's PLY reader takes version 1.0"));
  EXPECT_TRUE(contains(header("format ascii\n" + vertex), "'format' takes a format and the version"));
  EXPECT_TRUE(contains(header(format + format + vertex), "line 3: a second format line"));
  EXPECT_TRUE(contains(header(vertex), "it has no format line"));
  EXPECT_TRUE(contains(header(format), "without elements"));
  EXPECT_TRUE(contains(header(format + vertex + "element vertex 0\n"), "a second 'vertex' element"));
  EXPECT_TRUE(contains(header(format + "element vertex\n"), "'element' takes a name and a count"));
  EXPECT_TRUE(contains(header(format + "element vertex -5\n"), "is '-5', not a whole number of 0 or more"));
  EXPECT_TRUE(contains(header(format + "comment " + std::string(5000, 'x') + "\n" + vertex),
    "line 3: longer than the 4,000 characters VTK's PLY reader takes"));
}

TEST(MeshFileCheck, AsciiDataLinesNeedExactlyTheirNumbers)
{
  const auto vertices = [](const std::string& lines) { return plyReason(asciiPly("4", "0", lines)); };
  EXPECT_EQ(vertices("0 0 0\n1 0 zero\n0 1 0\n0 0 1\n"),
    "'t.ply' has a broken ascii PLY line 11 (vertex 1): 'zero' is not a number (property 'z')");
  EXPECT_EQ(vertices("0 0 0\n1 0\n0 1 0\n0 0 1\n"),
    "'t.ply' has a broken ascii PLY line 11 (vertex 1): it ends after 2 numbers, before property 'z'");
  EXPECT_TRUE(contains(vertices("0 0 0\n1 0 0 7\n0 1 0\n0 0 1\n"),
    "line 11 (vertex 1): it has more numbers than the properties of the vertex element take (the first one more: "
    "'7')"));
  EXPECT_TRUE(contains(vertices("0 0 0\n\n1 0 0\n0 1 0\n0 0 1\n"), "line 11 (vertex 1): it ends after 0 numbers"));
  EXPECT_EQ(vertices(std::string(TetrahedronVertices) + "5 5 5\n"),
    "'t.ply' has more lines than its header declares: line 14 ('5 5 5') comes after the last of the 4 vertices and "
    "0 faces; the counts do not match the data: export the mesh again");
  EXPECT_TRUE(contains(vertices("0 0 0\n1 0 0\n0 1 0\n0 0 " + std::string(4100, '1') + "\n"),
    "line 13 (vertex 3): it is longer than the 4,000 characters VTK's PLY reader takes"));
  const std::string typed = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                            "property float z\nproperty uchar red\nend_header\n";
  EXPECT_TRUE(
    contains(plyReason(typed + "0 0 0 300\n"), "300 is outside the range of uchar, 0 to 255 (property 'red')"));
  EXPECT_TRUE(contains(plyReason(typed + "0 0 0 1.5\n"), "'1.5' is not a whole number (property 'red', uchar)"));
  EXPECT_TRUE(contains(plyReason(typed + "0 0 0 -1\n"), "-1 is outside the range of uchar"));
  EXPECT_TRUE(contains(plyReason(asciiPly("4", "1", std::string(TetrahedronVertices) + "3 0 1\n")),
    "line 14 (face 0): it ends after 3 numbers, before item 2 of the 3 of list 'vertex_indices'"));
}

TEST(MeshFileCheck, BinaryPlyWithBytesAfterItsDataIsRejected)
{
  EXPECT_EQ(plyReason(binaryPly(false) + "xyz"),
    "'t.ply' has 3 bytes after the 4 vertices and 4 faces its header declares: the counts do not match the data; "
    "export the mesh again");
}

// ------------------------------------------------------------------------------------------------ STL

TEST(MeshFileCheck, AcceptsGoodBinaryStl)
{
  for (const std::string& header : { std::string(), std::string("solid made by an exporter that says solid") })
  {
    const MeshFileCheckResult result = stl(binaryStl(3, header));
    EXPECT_TRUE(result.ok) << result.reason;
    EXPECT_EQ(result.format, "binary STL");
    EXPECT_EQ(result.faces, 3);
    EXPECT_EQ(result.vertices, 9);
  }
  EXPECT_EQ(stlReason(binaryStl(0)), ""); // no triangles: for the caller to judge
}

TEST(MeshFileCheck, EveryCutOfABinaryStlIsRejected)
{
  const std::string bytes = binaryStl(3, "solid but binary");
  for (std::size_t size = 1; size < bytes.size(); ++size)
  {
    const std::string reason = stlReason(bytes.substr(0, size));
    EXPECT_NE(reason, "") << size;
    if (size >= 84)
    {
      EXPECT_EQ(reason,
        "'t.stl' is truncated: its header declares 3 triangles, 234 bytes, but the file has " + std::to_string(size) +
          " bytes; export or copy it again");
    }
  }
  EXPECT_EQ(stlReason(binaryStl(3).substr(0, 40)),
    "'t.stl' is too short for a binary STL: it has 40 bytes, and the header alone takes 84; export or copy it again");
  EXPECT_EQ(stlReason(binaryStl(3) + std::string(50, '\0')),
    "'t.stl' has 50 bytes more than the 3 triangles its header declares (234 bytes); its size fits 4 triangles: "
    "the count is wrong or the file is not a binary STL; export the mesh again");
  // A binary STL cut to 5,000 of its 292,884 bytes.
  EXPECT_EQ(checkStl(binaryStl(5856).substr(0, 5000), "cut.stl").reason,
    "'cut.stl' is truncated: its header declares 5,856 triangles, 292,884 bytes, but the file has 5,000 bytes; "
    "export or copy it again");
}

TEST(MeshFileCheck, AcceptsGoodAsciiStl)
{
  const MeshFileCheckResult result = stl(asciiStl(2));
  EXPECT_TRUE(result.ok) << result.reason;
  EXPECT_EQ(result.format, "ascii STL");
  EXPECT_EQ(result.faces, 2);
  // Upper case, CRLF, blank lines, a colour line, two solids, no final newline.
  EXPECT_EQ(stlReason("SOLID a\r\n\r\ncolor 1 0 0\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\n"
                      "VERTEX 1 0 0\r\nVERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID a\r\n" +
              asciiStl(1) + "solid c\nendsolid"),
    "");
}

TEST(MeshFileCheck, EveryCutOfAnAsciiStlBeforeEndsolidIsTruncated)
{
  const std::string text = asciiStl(3);
  const std::size_t end = text.rfind("endsolid");
  for (std::size_t size = text.find('\n') + 1; size < end; ++size)
  {
    EXPECT_TRUE(contains(stlReason(text.substr(0, size)), "is truncated")) << size << ": " << text.substr(0, size);
  }
  EXPECT_EQ(stlReason(text.substr(0, end)),
    "'t.stl' is truncated: the file ends after 3 facets without 'endsolid'; export or copy it again");
  EXPECT_EQ(stlReason(text.substr(0, text.find("endloop"))),
    "'t.stl' is truncated: the file ends inside facet 0, before 'endloop'; export or copy it again");
}

TEST(MeshFileCheck, BrokenAsciiStlLinesNameTheLine)
{
  EXPECT_EQ(stlReason("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0\nvertex 1 0 0\n"),
    "'t.stl' is a broken ASCII STL: line 4: a vertex takes three numbers: 'vertex 0 0'; export the mesh again");
  EXPECT_TRUE(contains(stlReason("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nendloop\n"),
    "line 5: expected 'vertex', found 'endloop' (a facet has 3 vertices, this one 1)"));
  EXPECT_TRUE(contains(stlReason("solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 x\n"), "three numbers"));
  EXPECT_TRUE(contains(stlReason(asciiStl(1) + "garbage\n"), "line 10: expected 'solid', found 'garbage' after"));
  EXPECT_TRUE(contains(stlReason("solid " + std::string(300, 'n') + "\n" + AsciiStlFacet + "endsolid\n"),
    "line 1: longer than the 254 characters VTK's STL reader takes"));
}

TEST(MeshFileCheck, ATextFileNamedStlIsNotAnStl)
{
  EXPECT_EQ(stlReason("just some notes\n"),
    "'t.stl' is not an STL file: it is text, so not a binary STL, but does not start with 'solid' as an ASCII STL "
    "does; give it the extension of its real format");
  EXPECT_TRUE(contains(stlReason(" \n\n\t\n"), "is not an STL file: it holds only blanks"));
  EXPECT_EQ(stlReason(""), "'t.stl' is empty; export or copy it again");
  // 84 + 50 bytes of text that a binary STL of one triangle could be: the reader takes it for ASCII, and says why.
  std::string text = std::string(80, ' ');
  text += std::string("\x01\0\0\0", 4) + std::string(50, 'x');
  EXPECT_TRUE(contains(stlReason(text), "its size fits a binary STL of 1 triangle, but its first 256 bytes are text"))
    << stlReason(text);
}

// ------------------------------------------------------------------------------------------------ files

TEST(MeshFileCheck, ChecksAFileByItsExtension)
{
  const std::filesystem::path folder = std::filesystem::temp_directory_path() / "lps_mesh_file_check_test";
  std::filesystem::create_directories(folder);
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(folder / name, std::ios::binary) << bytes;
    return (folder / name).string();
  };
  EXPECT_TRUE(checkMeshFile(write("good.ply", binaryPly(false))).ok);
  EXPECT_TRUE(checkMeshFile(write("GOOD.STL", binaryStl(2))).ok);
  const std::string cut = write("cut.PLY", binaryPly(false).substr(0, 200));
  EXPECT_TRUE(contains(checkMeshFile(cut).reason, "'" + cut + "' is truncated"));
  EXPECT_TRUE(checkMeshFile(write("notes.off", "not checked here")).ok); // the OFF reader checks its own files
  const std::string missing = (folder / "missing.stl").string();
  EXPECT_TRUE(contains(checkMeshFile(missing).reason, "'" + missing + "' cannot be read"));
  EXPECT_TRUE(hasMeshFileCheck("a/b.Ply") && hasMeshFileCheck("x.stl") && !hasMeshFileCheck("x.obj"));
  std::filesystem::remove_all(folder);
}

TEST(MeshFileCheck, FuzzerFindingsStayFixed)
{
  // Every input a fuzzer found (Testing/Fuzz/regressions) gets a well-formed verdict from both checks.
  int inputs = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(LPS_FUZZ_REGRESSIONS)))
  {
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    ply(bytes.str());
    stl(bytes.str());
    ++inputs;
  }
  EXPECT_GE(inputs, 1);
}

} // namespace
} // namespace lps
