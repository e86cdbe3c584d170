#include "vtkOFFMeshReader.h"

#include "lpsTestHelpers.h"

#include <vtkCellData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace
{

struct ReadResult
{
  vtkSmartPointer<vtkPolyData> mesh;
  std::vector<std::string> errors;
};

ReadResult readFile(const std::string& path)
{
  auto reader = vtkSmartPointer<vtkOFFMeshReader>::New();
  MessageCatcher messages(reader);
  reader->SetFileName(path.c_str());
  reader->Update();
  ReadResult result{ vtkSmartPointer<vtkPolyData>::New(), messages.Errors };
  result.mesh->ShallowCopy(reader->GetOutput());
  return result;
}

ReadResult readText(const std::string& name, const std::string& text)
{
  std::filesystem::create_directories(LPS_TEST_TEMP);
  const std::string path = std::string(LPS_TEST_TEMP) + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return readFile(path);
}

bool anyContains(const std::vector<std::string>& messages, const std::string& part)
{
  for (const auto& m : messages)
  {
    if (m.find(part) != std::string::npos)
    {
      return true;
    }
  }
  return false;
}

TEST(vtkOFFMeshReader, ReadsTheBundledMeshes)
{
  const struct
  {
    const char* name;
    vtkIdType points, cells;
  } meshes[] = { { "bunny_npm.off", 1839, 3674 }, { "teapot_npm.off", 792, 992 }, { "sphere.off", 162, 320 },
    { "cube.off", 8, 12 } };
  for (const auto& m : meshes)
  {
    const ReadResult r = readFile(std::string(LPS_TEST_DATA) + "/" + m.name);
    EXPECT_TRUE(r.errors.empty()) << m.name;
    EXPECT_EQ(r.mesh->GetNumberOfPoints(), m.points) << m.name;
    EXPECT_EQ(r.mesh->GetNumberOfPolys(), m.cells) << m.name;
    EXPECT_TRUE(r.mesh->GetPoints()->GetData()->IsA("vtkDoubleArray"));
  }
  EXPECT_EQ(vtkOFFMeshReader::CanReadFile((std::string(LPS_TEST_DATA) + "/cube.off").c_str()), 1);
  EXPECT_EQ(vtkOFFMeshReader::CanReadFile((std::string(LPS_TEST_DATA) + "/bob_small.ply").c_str()), 0);
}

TEST(vtkOFFMeshReader, CommentsCRLFAndColours)
{
  const ReadResult crlf =
    readText("crlf.off", "OFF\r\n# comment\r\n4 2 0\r\n0 0 0\r\n1 0 0\r\n1 1 0\r\n0 1 0\r\n3 0 1 2\r\n3 0 2 3\r\n");
  EXPECT_TRUE(crlf.errors.empty());
  EXPECT_EQ(crlf.mesh->GetNumberOfPolys(), 2);
  const ReadResult coff =
    readText("colours.off", "COFF\n3 1 0\n0 0 0 1 0 0 1\n1 0 0 0 1 0 1\n0 1 0 0 0 1 1\n3 0 1 2 255 128 0\n");
  ASSERT_TRUE(coff.errors.empty());
  auto* colors = vtkUnsignedCharArray::SafeDownCast(coff.mesh->GetPointData()->GetArray("Colors"));
  ASSERT_NE(colors, nullptr);
  EXPECT_EQ(colors->GetNumberOfComponents(), 4);
  EXPECT_EQ(colors->GetValue(0), 255); // 0..1 values scaled to 0..255
  EXPECT_EQ(colors->GetValue(1), 0);
  auto* faceColors = vtkUnsignedCharArray::SafeDownCast(coff.mesh->GetCellData()->GetArray("Colors"));
  ASSERT_NE(faceColors, nullptr);
  EXPECT_EQ(faceColors->GetValue(1), 128); // 0..255 values kept
}

TEST(vtkOFFMeshReader, BrokenFilesGiveAnErrorAndAnEmptyOutput)
{
  const struct
  {
    const char* name;
    const char* text;
    const char* message;
  } cases[] = {
    { "empty.off", "", "empty" },
    { "truncated.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n", "truncated" },
    { "lying.off", "OFF\n# padding padding padding padding padding\n3 5 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "after 1 of 5 faces" },
    { "index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n", "vertex 9" },
    { "huge.off", "OFF\n2147483647 2147483647 0\n0 0 0\n", "more than a file" },
    { "garbage.off", "\x89PNG\r\n\x1a\n\x01\x02", "header keyword" },
  };
  for (const auto& c : cases)
  {
    const ReadResult r = readText(c.name, c.text);
    EXPECT_TRUE(anyContains(r.errors, c.message)) << c.name;
    EXPECT_EQ(r.mesh->GetNumberOfPoints(), 0) << c.name;
  }
  EXPECT_TRUE(anyContains(readFile(LPS_TEST_TEMP).errors, "is a directory"));
  EXPECT_TRUE(anyContains(readFile("/nonexistent/mesh.off").errors, "Cannot open"));
}

} // namespace
