// Bad input for vtkBestViewSelector: every bad mesh of lpsBadInputCases.h, and its out-of-range parameters. It renders
// offscreen, so this runs in lpsBestViewTests (the X display, one test at a time).
#include "vtkBestViewSelector.h"

#include "lpsBadInputCases.h"

#include <vtkSMPTools.h>

#include <fstream>

namespace
{

using namespace badinputs;

vtkSmartPointer<vtkBestViewSelector> smallSearch()
{
  auto f = vtkSmartPointer<vtkBestViewSelector>::New();
  f->SetNumberOfCandidateViews(12);
  f->SetSearchTolerance(20.0);
  f->SetImageSize(64);
  f->SetLevel(2);
  return f;
}

// C computed, E empty + warning, X error: the same reading as TestBadInputs.cxx.
const std::map<std::string, char>& expected()
{
  static const std::map<std::string, char> table = {
    { "empty polydata", 'E' },
    { "points, no cells", 'E' },
    { "only vertex cells", 'E' },
    { "only line cells", 'E' },
    { "quads and a pentagon", 'C' },
    { "a NaN coordinate", 'X' },
    { "an infinite coordinate", 'X' },
    { "duplicated vertices", 'C' },
    { "zero-area and needle triangles", 'C' },
    { "non-manifold edge", 'C' },
    { "non-manifold vertex", 'C' },
    { "isolated vertices", 'C' },
    { "two connected components", 'C' },
    { "open surface with boundary", 'C' },
    { "3 vertices", 'C' },
    { "coordinates of 1e12", 'C' },
    { "coordinates of 1e-12", 'C' },
  };
  return table;
}

TEST(vtkBestViewSelector, EveryBadMesh)
{
  std::ofstream table(std::string(LPS_TEST_TEMP) + "/bad_inputs_bestview_table.md");
  table << "| input | outcome | message |\n|---|---|---|\n";
  for (const MeshCase& meshCase : meshCases())
  {
    Mesh input = meshCase.make();
    addArrays(input, "LPS");
    vtkSmartPointer<vtkAlgorithm> filter = smallSearch();
    const RunResult run = runAndCheck(filter, input, "Visible", std::string("BestView on ") + meshCase.name);
    const char got = run.outcome == Outcome::Computed ? 'C' : (run.outcome == Outcome::Empty ? 'E' : 'X');
    EXPECT_EQ(got, expected().at(meshCase.name)) << meshCase.name << ": " << run.message;
    table << "| " << meshCase.name << " | " << outcomeName(run.outcome) << " | " << run.message << " |\n";
  }
}

TEST(vtkBestViewSelector, OutOfRangeParametersGiveClearErrors)
{
  const struct
  {
    const char* what;
    std::function<void(vtkBestViewSelector*)> set;
    const char* message;
  } cases[] = {
    { "0 views", [](vtkBestViewSelector* f) { f->SetNumberOfCandidateViews(0); }, "NumberOfCandidateViews is 0" },
    { "-5 views", [](vtkBestViewSelector* f) { f->SetNumberOfCandidateViews(-5); }, "NumberOfCandidateViews is -5" },
    { "-1 seed views", [](vtkBestViewSelector* f) { f->SetNumberOfSeedViews(-1); }, "NumberOfSeedViews is -1" },
    { "21 seed views", [](vtkBestViewSelector* f) { f->SetNumberOfSeedViews(21); }, "NumberOfSeedViews is 21" },
    { "image 8 px", [](vtkBestViewSelector* f) { f->SetImageSize(8); }, "ImageSize is 8" },
    { "view angle 180", [](vtkBestViewSelector* f) { f->SetViewAngle(180.0); }, "ViewAngle is 180" },
    { "tolerance 0", [](vtkBestViewSelector* f) { f->SetSearchTolerance(0.0); }, "SearchTolerance is 0" },
    { "level 0", [](vtkBestViewSelector* f) { f->SetLevel(0); }, "Level is 0" },
    { "level 5 of 4", [](vtkBestViewSelector* f) { f->SetLevel(5); }, "Level is 5 but LPS has 4 levels" },
  };
  for (const auto& c : cases)
  {
    Mesh input = sphere();
    addArrays(input, "LPS");
    // The selector itself, not a SafeDownCast of a vtkAlgorithm pointer: with Debian's VTK 9.1 the setter lambda
    // crashed on the cast pointer (gdb, Testing/check-plain-vtk.sh); with this, all 9 best-view tests pass there.
    vtkSmartPointer<vtkBestViewSelector> filter = smallSearch();
    c.set(filter);
    const RunResult run = runAndCheck(filter, input, "Visible", c.what);
    EXPECT_EQ(run.outcome, Outcome::Error) << c.what;
    EXPECT_NE(run.message.find(c.message), std::string::npos) << c.what << ": " << run.message;
  }
  Mesh noSignature = sphere();
  addArrays(noSignature, "Other");
  const RunResult run = runAndCheck(smallSearch(), noSignature, "Visible", "no LPS array");
  EXPECT_EQ(run.outcome, Outcome::Error);
  EXPECT_NE(run.message.find("no point array LPS"), std::string::npos) << run.message;
}

TEST(vtkBestViewSelector, AnAbortFromAProgressObserverStopsPromptlyWithAnEmptyOutput)
{
  Mesh input = readBundled("bunny_npm.off");
  addArrays(input, "LPS");
  vtkSmartPointer<vtkAlgorithm> filter = smallSearch();
  MessageCatcher messages(filter);
  const AbortOnProgress probe(filter, 0.05); // inside the search
  filter->SetInputDataObject(input);
  filter->Update();
  EXPECT_TRUE(probe.Aborted);
  EXPECT_EQ(probe.EventsAfterAbort, 0);
  EXPECT_EQ(vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
  EXPECT_TRUE(messages.Errors.empty());
}

TEST(vtkBestViewSelector, OneAndTwoThreadsAgreeBitForBit)
{
  Mesh input = readBundled("bunny_npm.off");
  addArrays(input, "LPS");
  std::vector<std::vector<double>> runs;
  for (const char* backend : { "Sequential", "STDThread" })
  {
    vtkSMPTools::SetBackend(backend);
    vtkSMPTools::Initialize(2);
    vtkSmartPointer<vtkAlgorithm> filter = smallSearch();
    filter->SetInputDataObject(input);
    filter->Update();
    auto* out = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
    runs.emplace_back();
    for (const char* name : { "Visible", "ViewFunction" })
    {
      vtkDataArray* array = out->GetPointData()->GetArray(name);
      ASSERT_NE(array, nullptr) << name;
      for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
      {
        runs.back().push_back(array->GetTuple1(i));
      }
    }
    for (const char* name : { "BestViewPosition", "BestViewUp", "BestViewScore" })
    {
      vtkDataArray* array = out->GetFieldData()->GetArray(name);
      ASSERT_NE(array, nullptr) << name;
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      {
        runs.back().push_back(array->GetComponent(0, c));
      }
    }
  }
  vtkSMPTools::SetBackend("Sequential");
  EXPECT_EQ(runs[0], runs[1]);
}

} // namespace
