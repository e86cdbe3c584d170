// Bad input: every filter on every bad mesh of the list, and every out-of-range parameter.
//
// Each (filter, mesh) pair must end in one of three outcomes, fixed per pair in the table below: Computed (the
// result array, no NaN/Inf in any new double array), Empty (no points, a warning saying why) or Error (an error
// message, no points). In every case the input's arrays, points and MTime are unchanged, and on success every
// input array is in the output. The table is also written to Testing/Temporary/bad_inputs_table.md with the
// first message of each pair (Documentation/robustness_section.md quotes it).
#include "vtkContextSignature.h"
#include "vtkHeatKernelSignature.h"
#include "vtkLabelSwopSegmentation.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkOFFMeshReader.h"
#include "vtkSignatureMatcher.h"
#include "vtkWaveKernelSignature.h"

#include "lpsBadInputCases.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace
{

using namespace badinputs;

// ---------------------------------------------------------------------------------------------------------------
// The filters, each set up fast (few levels, small K) on its usual input.

struct FilterCase
{
  const char* name;
  const char* signatureArray; ///< the stand-in signature the input gets (nullptr: none)
  const char* result;         ///< the array success adds
  std::function<vtkSmartPointer<vtkAlgorithm>()> make;
};

const std::vector<FilterCase>& filterCases()
{
  static const std::vector<FilterCase> cases = {
    { "3DLPS", nullptr, "LPS",
      [] {
        auto f = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
        f->RobustOff(); // the paper's mode (Robust is the default)
        f->SetNumberOfLevels(4);
        f->OutputDeltaCoordinatesOn();
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Context", "LPS", "ContextLPS",
      [] {
        auto f = vtkSmartPointer<vtkContextSignature>::New();
        f->RobustOff(); // the paper's mode (Robust is the default)
        f->SetNumberOfRings(3);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Matcher", "ContextLPS", "ChiSquareDistance",
      [] {
        auto f = vtkSmartPointer<vtkSignatureMatcher>::New();
        f->SetSourcePointId(1);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "Segmentation", "LPS", "SegmentId",
      [] {
        auto f = vtkSmartPointer<vtkLabelSwopSegmentation>::New();
        f->SetNumberOfSegments(2);
        f->SetLevel(2);
        f->SetNumberOfRings(1);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "HKS", nullptr, "HKS",
      [] {
        auto f = vtkSmartPointer<vtkHeatKernelSignature>::New();
        f->SetNumberOfEigenpairs(6);
        f->SetNumberOfSamples(5);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
    { "WKS", nullptr, "WKS",
      [] {
        auto f = vtkSmartPointer<vtkWaveKernelSignature>::New();
        f->SetNumberOfEigenpairs(6);
        f->SetNumberOfSamples(5);
        return vtkSmartPointer<vtkAlgorithm>(f);
      } },
  };
  return cases;
}

// The expected outcome of every (mesh, filter) pair, in filterCases() order: C computed, E empty + warning, X error.
const std::map<std::string, std::string>& expected()
{
  static const std::map<std::string, std::string> table = {
    // clang-format off
    //                                  3DLPS Context Matcher Segment HKS WKS
    { "empty polydata",                 "EEEEEE" },
    { "points, no cells",               "EECEEE" }, // the matcher needs only the signature
    { "only vertex cells",              "EECEEE" },
    { "only line cells",                "EECEEE" },
    { "quads and a pentagon",           "CCCCCC" },
    { "a NaN coordinate",               "XXXXXX" },
    { "an infinite coordinate",         "XXXXXX" },
    { "duplicated vertices",            "CCCCCC" },
    { "zero-area and needle triangles", "CCCCXX" }, // the collinear triangle's midpoint has no area
    { "non-manifold edge",              "CCCCCC" },
    { "non-manifold vertex",            "CCCCCC" },
    { "isolated vertices",              "CCCCXX" }, // no area, no mass: L φ = λ M φ is singular
    { "two connected components",       "CCCCCC" },
    { "open surface with boundary",     "CCCCCC" },
    { "3 vertices",                     "CCCCXX" },
    { "coordinates of 1e12",            "CCCCCC" },
    { "coordinates of 1e-12",           "CCCCCC" },
    // clang-format on
  };
  return table;
}

char letter(Outcome o)
{
  return o == Outcome::Computed ? 'C' : (o == Outcome::Empty ? 'E' : 'X');
}

TEST(BadInputs, EveryFilterOnEveryBadMesh)
{
  const std::string temp = LPS_TEST_TEMP;
  std::ofstream table(temp + "/bad_inputs_table.md");
  table << "| input | filter | outcome | message |\n|---|---|---|---|\n";
  int pairs = 0;
  for (const MeshCase& meshCase : meshCases())
  {
    std::string got;
    for (const FilterCase& filterCase : filterCases())
    {
      Mesh input = meshCase.make();
      if (filterCase.signatureArray)
      {
        addArrays(input, filterCase.signatureArray);
      }
      else
      {
        addArrays(input, "Unrelated");
      }
      const std::string label = std::string(filterCase.name) + " on " + meshCase.name;
      vtkSmartPointer<vtkAlgorithm> filter = filterCase.make();
      const RunResult run = runAndCheck(filter, input, filterCase.result, label);
      got += letter(run.outcome);
      table << "| " << meshCase.name << " | " << filterCase.name << " | " << outcomeName(run.outcome) << " | "
            << run.message << " |\n";
      ++pairs;
    }
    auto it = expected().find(meshCase.name);
    ASSERT_NE(it, expected().end()) << meshCase.name;
    EXPECT_EQ(got, it->second) << meshCase.name << " (3DLPS Context Matcher Segmentation HKS WKS)";
  }
  std::cout << pairs << " (mesh, filter) pairs; table in " << temp << "/bad_inputs_table.md\n";
}

TEST(BadInputs, IsolatedVerticesGetAZeroSignature)
{
  Mesh input = meshCases()[11].make();
  ASSERT_STREQ(meshCases()[11].name, "isolated vertices");
  auto filter = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  filter->RobustOff(); // the paper's mode (Robust is the default)
  filter->SetNumberOfLevels(4);
  filter->SetInputData(input);
  filter->Update();
  vtkDataArray* lps = filter->GetOutput()->GetPointData()->GetArray("LPS");
  ASSERT_NE(lps, nullptr);
  for (vtkIdType i = 162; i < 165; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      EXPECT_EQ(lps->GetComponent(i, k), 0.0) << i; // δ = 0: an empty 1-ring
    }
  }
  EXPECT_GT(lps->GetComponent(0, 0), 0.0);
}

// ---------------------------------------------------------------------------------------------------------------
// Out-of-range parameters and missing or wrong arrays: an error that names the parameter, an empty output.

struct ParameterCase
{
  const char* filter;
  const char* what;
  std::function<vtkSmartPointer<vtkAlgorithm>()> make;
  std::function<Mesh()> input;
  const char* message; ///< part of the expected error
};

template<typename Filter>
std::function<vtkSmartPointer<vtkAlgorithm>()> configured(std::function<void(Filter*)> set)
{
  return [set] {
    auto f = vtkSmartPointer<Filter>::New();
    set(f);
    return vtkSmartPointer<vtkAlgorithm>(f);
  };
}

/// The sphere with a stand-in signature named `name` (4 components), changed by `edit`.
std::function<Mesh()> sphereWith(const char* name, std::function<void(vtkPolyData*)> edit = {})
{
  return [name, edit] {
    Mesh mesh = sphere();
    addArrays(mesh, name);
    if (edit)
    {
      edit(mesh);
    }
    return mesh;
  };
}

void shortenArray(vtkPolyData* mesh, const char* name)
{
  mesh->GetPointData()->GetArray(name)->SetNumberOfTuples(mesh->GetNumberOfPoints() - 1);
}

void putNaN(vtkPolyData* mesh, const char* name)
{
  mesh->GetPointData()->GetArray(name)->SetComponent(7, 1, std::nan(""));
}

using LPS = vtkLaplacianPyramidSignature;
using Context = vtkContextSignature;
using Matcher = vtkSignatureMatcher;
using Segmentation = vtkLabelSwopSegmentation;

const std::vector<ParameterCase>& parameterCases()
{
  static const std::vector<ParameterCase> cases = {
    { "3DLPS", "0 levels", configured<LPS>([](LPS* f) { f->SetNumberOfLevels(0); }), sphereWith("X"),
      "NumberOfLevels is 0; set it to 1 or more" },
    { "3DLPS", "-3 levels", configured<LPS>([](LPS* f) { f->SetNumberOfLevels(-3); }), sphereWith("X"),
      "NumberOfLevels is -3" },
    { "3DLPS", "SigmaFactor 0", configured<LPS>([](LPS* f) { f->SetSigmaFactor(0.0); }), sphereWith("X"),
      "SigmaFactor is 0" },
    { "3DLPS", "Sigma -1", configured<LPS>([](LPS* f) { f->SetSigma(-1.0); }), sphereWith("X"), "Sigma is -1" },
    { "Context", "-1 rings", configured<Context>([](Context* f) { f->SetNumberOfRings(-1); }), sphereWith("LPS"),
      "NumberOfRings is -1; set it to 0 or more" },
    { "Context", "no signature array", configured<Context>([](Context*) {}), sphereWith("Other"),
      "no point signature array" },
    { "Context", "a signature of n-1 tuples", configured<Context>([](Context*) {}),
      sphereWith("LPS", [](vtkPolyData* m) { shortenArray(m, "LPS"); }), "has 161 tuples for 162 points" },
    { "Context", "NaN in the signature", configured<Context>([](Context*) {}),
      sphereWith("LPS", [](vtkPolyData* m) { putNaN(m, "LPS"); }), "NaN or infinite values" },
    { "Matcher", "source point 162 of 162", configured<Matcher>([](Matcher* f) { f->SetSourcePointId(162); }),
      sphereWith("ContextLPS"), "Source point 162 is out of range" },
    { "Matcher", "source point -1", configured<Matcher>([](Matcher* f) { f->SetSourcePointId(-1); }),
      sphereWith("ContextLPS"), "Source point -1 is out of range" },
    { "Matcher", "one bad id of a list", configured<Matcher>([](Matcher* f) {
       f->AddSourcePointId(3);
       f->AddSourcePointId(1000);
     }),
      sphereWith("ContextLPS"), "Source point 1000 is out of range" },
    { "Matcher", "0 candidates", configured<Matcher>([](Matcher* f) { f->SetNumberOfCandidates(0); }),
      sphereWith("ContextLPS"), "NumberOfCandidates is 0" },
    { "Matcher", "merge factor -1", configured<Matcher>([](Matcher* f) { f->SetMergeDistanceFactor(-1.0); }),
      sphereWith("ContextLPS"), "MergeDistanceFactor is -1" },
    { "Matcher", "no ContextLPS array", configured<Matcher>([](Matcher*) {}), sphereWith("LPS"),
      "no signature array to match" },
    { "Matcher", "a signature of n-1 tuples", configured<Matcher>([](Matcher*) {}),
      sphereWith("ContextLPS", [](vtkPolyData* m) { shortenArray(m, "ContextLPS"); }), "one tuple per point" },
    { "Matcher", "NaN in the signature", configured<Matcher>([](Matcher*) {}),
      sphereWith("ContextLPS", [](vtkPolyData* m) { putNaN(m, "ContextLPS"); }), "NaN or infinite values" },
    { "Segmentation", "0 segments", configured<Segmentation>([](Segmentation* f) {
       f->SetNumberOfSegments(0);
       f->SetLevel(1);
     }),
      sphereWith("LPS"), "NumberOfSegments is 0" },
    { "Segmentation", "-2 segments", configured<Segmentation>([](Segmentation* f) {
       f->SetNumberOfSegments(-2);
       f->SetLevel(1);
     }),
      sphereWith("LPS"), "NumberOfSegments is -2" },
    { "Segmentation", "163 segments on 162 points", configured<Segmentation>([](Segmentation* f) {
       f->SetNumberOfSegments(163);
       f->SetLevel(1);
     }),
      sphereWith("LPS"), "NumberOfSegments is 163 but the mesh has only 162 points" },
    { "Segmentation", "-1 rings", configured<Segmentation>([](Segmentation* f) {
       f->SetNumberOfRings(-1);
       f->SetLevel(1);
     }),
      sphereWith("LPS"), "NumberOfRings is -1; use 0 or more" },
    { "Segmentation", "level 0", configured<Segmentation>([](Segmentation* f) { f->SetLevel(0); }), sphereWith("LPS"),
      "Level is 0 but the signature has levels 1..4" },
    { "Segmentation", "level 5 of 4", configured<Segmentation>([](Segmentation* f) { f->SetLevel(5); }),
      sphereWith("LPS"), "Level is 5 but the signature has levels 1..4" },
    { "Segmentation", "density sigma -1", configured<Segmentation>([](Segmentation* f) {
       f->SetSigma(-1.0);
       f->SetLevel(1);
     }),
      sphereWith("LPS"), "Sigma is -1; use a finite Sigma >= 0" },
    { "Segmentation", "no LPS array", configured<Segmentation>([](Segmentation* f) { f->SetLevel(1); }),
      sphereWith("Other"), "no point signature" },
    { "Segmentation", "a signature of n-1 tuples", configured<Segmentation>([](Segmentation* f) { f->SetLevel(1); }),
      sphereWith("LPS", [](vtkPolyData* m) { shortenArray(m, "LPS"); }), "no point signature" },
    { "Segmentation", "NaN in the signature", configured<Segmentation>([](Segmentation* f) { f->SetLevel(2); }),
      sphereWith("LPS", [](vtkPolyData* m) { putNaN(m, "LPS"); }), "not finite at point 7" },
    { "HKS", "1 eigenpair",
      configured<vtkHeatKernelSignature>([](vtkHeatKernelSignature* f) { f->SetNumberOfEigenpairs(1); }),
      sphereWith("X"), "NumberOfEigenpairs is 1; set it to 2 or more" },
    { "HKS", "162 eigenpairs on 162 points",
      configured<vtkHeatKernelSignature>([](vtkHeatKernelSignature* f) { f->SetNumberOfEigenpairs(162); }),
      sphereWith("X"), "only 162 points" },
    { "HKS", "0 times", configured<vtkHeatKernelSignature>([](vtkHeatKernelSignature* f) {
       f->SetNumberOfEigenpairs(6);
       f->SetNumberOfSamples(0);
     }),
      sphereWith("X"), "NumberOfSamples is 0" },
    { "WKS", "-4 eigenpairs",
      configured<vtkWaveKernelSignature>([](vtkWaveKernelSignature* f) { f->SetNumberOfEigenpairs(-4); }),
      sphereWith("X"), "NumberOfEigenpairs is -4" },
    { "WKS", "-2 energies", configured<vtkWaveKernelSignature>([](vtkWaveKernelSignature* f) {
       f->SetNumberOfEigenpairs(6);
       f->SetNumberOfSamples(-2);
     }),
      sphereWith("X"), "NumberOfSamples is -2" },
    { "WKS", "2 eigenpairs (one nonzero)",
      configured<vtkWaveKernelSignature>([](vtkWaveKernelSignature* f) { f->SetNumberOfEigenpairs(2); }),
      sphereWith("X"), "at least two nonzero eigenvalues" },
  };
  return cases;
}

TEST(BadInputs, OutOfRangeParametersAndBadArraysGiveClearErrors)
{
  const std::string temp = LPS_TEST_TEMP;
  std::ofstream table(temp + "/bad_parameters_table.md");
  table << "| filter | parameter or array | message |\n|---|---|---|\n";
  const std::map<std::string, const char*> results = { { "3DLPS", "LPS" }, { "Context", "ContextLPS" },
    { "Matcher", "ChiSquareDistance" }, { "Segmentation", "SegmentId" }, { "HKS", "HKS" }, { "WKS", "WKS" } };
  for (const ParameterCase& c : parameterCases())
  {
    const std::string label = std::string(c.filter) + ", " + c.what;
    Mesh input = c.input();
    vtkSmartPointer<vtkAlgorithm> filter = c.make();
    const RunResult run = runAndCheck(filter, input, results.at(c.filter), label);
    EXPECT_EQ(run.outcome, Outcome::Error) << label;
    EXPECT_NE(run.message.find(c.message), std::string::npos) << label << ": " << run.message;
    table << "| " << c.filter << " | " << c.what << " | " << run.message << " |\n";
  }
  std::cout << parameterCases().size() << " parameter cases; table in " << temp << "/bad_parameters_table.md\n";
}

// ---------------------------------------------------------------------------------------------------------------
// The OFF reader on broken files (TestOFFMeshReader.cxx has six more): an error naming the problem, no points.

TEST(BadInputs, BrokenOffFilesGiveAnErrorAndAnEmptyOutput)
{
  const std::string temp = LPS_TEST_TEMP;
  std::filesystem::create_directories(temp + "/bad_off");
  std::string garbage = "OFF\n3 1 0\n";
  for (int i = 0; i < 256; ++i)
  {
    garbage += static_cast<char>((i * 37) & 0xff); // binary after a valid header, NUL bytes included
  }
  const struct
  {
    const char* name;
    std::string text;
    const char* message;
  } cases[] = {
    { "zero_bytes.off", "", "empty" }, { "header_only.off", "OFF\n", "ends before the vertex and face counts" },
    { "truncated_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", "" },
    { "negative_vertices.off", "OFF\n-3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "negative or exceed 2^31-1" },
    { "negative_faces.off", "OFF\n3 -1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "negative or exceed 2^31-1" },
    { "two_to_the_31.off", "OFF\n2147483648 1 0\n0 0 0\n", "negative or exceed 2^31-1" },
    { "faces_2_to_the_31.off", "OFF\n3 2147483648 0\n0 0 0\n1 0 0\n0 1 0\n", "negative or exceed 2^31-1" },
    { "more_faces_than_present.off", "OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + std::string(40, ' '), "faces" },
    { "corner_count_2_to_the_31.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2147483648 0 1 2\n", "" },
    { "negative_corner_count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n", "" },
    { "negative_index.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", "" },
    { "index_past_the_end.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", "vertex 3" },
    { "text_for_a_number.off", "OFF\n3 1 0\n0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", "'zero' is not a number" },
    { "binary_garbage.off", garbage, "is not a number" }, // quoted as \xNN, a NUL included
  };
  for (const auto& c : cases)
  {
    const std::string path = temp + "/bad_off/" + c.name;
    std::ofstream(path, std::ios::binary) << c.text;
    auto reader = vtkSmartPointer<vtkOFFMeshReader>::New();
    MessageCatcher messages(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    ASSERT_FALSE(messages.Errors.empty()) << c.name;
    EXPECT_TRUE(messages.errorContains(c.message)) << c.name << ": " << messages.Errors.front();
    EXPECT_GT(shortMessage(messages.Errors.front()).size(), 30u) << c.name;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << c.name;
    std::cout << c.name << ": " << shortMessage(messages.Errors.front()) << "\n";
  }
  for (const std::string path : { temp, temp + "/no_such_directory/mesh.off" })
  {
    auto reader = vtkSmartPointer<vtkOFFMeshReader>::New();
    MessageCatcher messages(reader);
    reader->SetFileName(path.c_str());
    reader->Update();
    EXPECT_FALSE(messages.Errors.empty()) << path;
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << path;
  }
}

} // namespace
