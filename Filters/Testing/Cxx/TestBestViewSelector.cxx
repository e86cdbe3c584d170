// vtkBestViewSelector: bad inputs, the rendered visibility against the exact ray cast, the search against the
// exhaustive reference, and rotation covariance. These tests render offscreen: they need an X display
// (ctest runs them under xvfb-run with the X-display lock); without one they are skipped.
#include "vtkBestViewSelector.h"
#include "vtkLaplacianPyramidSignature.h"

#include "RayVisibility.h"
#include "ViewSphere.h"
#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool haveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

#define REQUIRE_DISPLAY()                                                                                            \
  if (!haveDisplay())                                                                                                \
  {                                                                                                                  \
    GTEST_SKIP() << "no X display: run under xvfb-run -a";                                                          \
  }

/// A bundled mesh with its 3DLPS (30 levels).
vtkSmartPointer<vtkPolyData> withSignature(const std::string& name)
{
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  signature->SetInputData(readBundled(name));
  signature->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(signature->GetOutput());
  return mesh;
}

Eigen::Vector3d fieldVector(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (array)
  {
    array->GetTuple(0, v.data());
  }
  return v;
}

double fieldScalar(vtkPolyData* mesh, const char* name)
{
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  EXPECT_NE(array, nullptr) << name;
  return array ? array->GetTuple1(0) : 0.0;
}

lps::Points positionsOf(vtkPolyData* mesh)
{
  lps::Points p(mesh->GetNumberOfPoints(), 3);
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    mesh->GetPoint(i, p.row(i).data());
  }
  return p;
}

lps::Triangles trianglesOf(vtkPolyData* mesh)
{
  lps::Triangles t(mesh->GetNumberOfPolys(), 3);
  vtkIdType row = 0;
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  auto polys = vtk::TakeSmartPointer(mesh->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell())
  {
    polys->GetCurrentCell(count, ids);
    if (count == 3)
    {
      t.row(row++) << static_cast<std::int32_t>(ids[0]), static_cast<std::int32_t>(ids[1]),
        static_cast<std::int32_t>(ids[2]);
    }
  }
  t.conservativeResize(row, 3);
  return t;
}

/// The same mesh rotated by R (points and nothing else: arrays are per point, so they carry over).
vtkSmartPointer<vtkPolyData> rotated(vtkPolyData* mesh, const Eigen::Matrix3d& r)
{
  auto copy = vtkSmartPointer<vtkPolyData>::New();
  copy->DeepCopy(mesh);
  for (vtkIdType i = 0; i < copy->GetNumberOfPoints(); ++i)
  {
    Eigen::Vector3d p;
    copy->GetPoint(i, p.data());
    p = r * p;
    copy->GetPoints()->SetPoint(i, p.data());
  }
  return copy;
}

double angleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  return std::atan2(a.normalized().cross(b.normalized()).norm(), a.normalized().dot(b.normalized())) * 180.0 / Pi;
}
} // namespace

TEST(vtkBestViewSelector, BadInputsFailWithAMessageAndLeaveTheInputAlone)
{
  vtkSmartPointer<vtkPolyData> sphere = readBundled("sphere.off");
  auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
  MessageCatcher messages(selector);
  selector->SetInputData(sphere);
  selector->Update(); // no LPS array
  EXPECT_TRUE(messages.errorContains("no point array LPS"));
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);

  vtkSmartPointer<vtkPolyData> mesh = withSignature("sphere.off");
  const int arrays = mesh->GetPointData()->GetNumberOfArrays();
  const int fields = mesh->GetFieldData()->GetNumberOfArrays();
  selector->SetInputData(mesh);
  selector->SetLevel(31);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("Level is 31 but LPS has 30 levels"));
  selector->SetLevel(0);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("Level is 0"));
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);
  selector->SetLevel(1);

  selector->SetImageSize(8);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("ImageSize is 8"));
  selector->SetImageSize(512);
  selector->SetViewAngle(180.0);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("ViewAngle is 180"));
  selector->SetViewAngle(30.0);
  selector->SetNumberOfCandidateViews(0);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("NumberOfCandidateViews is 0"));
  selector->SetNumberOfCandidateViews(42);
  selector->SetSearchTolerance(0.0);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("SearchTolerance is 0"));
  selector->SetSearchTolerance(0.5);
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);

  selector->SetViewFunction(vtkBestViewSelector::VIEW_FUNCTION_ARRAY);
  selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "NoSuchArray");
  selector->Update();
  EXPECT_TRUE(messages.errorContains("no point array is chosen"));
  auto shortArray = vtkSmartPointer<vtkDoubleArray>::New();
  shortArray->SetName("Short");
  shortArray->SetNumberOfTuples(10);
  shortArray->FillValue(1.0);
  vtkSmartPointer<vtkPolyData> withShort = vtkSmartPointer<vtkPolyData>::New();
  withShort->ShallowCopy(mesh);
  withShort->GetPointData()->AddArray(shortArray);
  selector->SetInputData(withShort);
  selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Short");
  selector->Update();
  EXPECT_TRUE(messages.errorContains("has 10 tuples for 162 points"));
  selector->SetInputData(mesh);
  selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "LPS");
  selector->SetArrayComponent(30);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("ArrayComponent is 30"));
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);

  selector->SetInputData(vtkSmartPointer<vtkPolyData>::New()); // empty: a warning and an empty output
  selector->Update();
  EXPECT_TRUE(messages.warningContains("best-view selection needs a triangle mesh"));
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);

  EXPECT_EQ(mesh->GetPointData()->GetNumberOfArrays(), arrays); // input untouched
  EXPECT_EQ(mesh->GetFieldData()->GetNumberOfArrays(), fields);
  EXPECT_EQ(sphere->GetPointData()->GetNumberOfArrays(), 0);
}

TEST(vtkBestViewSelector, OutputsArraysCameraAndTheViewSphere)
{
  REQUIRE_DISPLAY();
  vtkSmartPointer<vtkPolyData> mesh = withSignature("bunny_npm.off");
  auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
  MessageCatcher messages(selector);
  selector->SetInputData(mesh);
  selector->Update();
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors.front();
  vtkPolyData* out = selector->GetOutput(0);
  ASSERT_EQ(out->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_NE(out->GetPointData()->GetArray("LPS"), nullptr); // input arrays passed through
  vtkDataArray* visible = out->GetPointData()->GetArray("Visible");
  vtkDataArray* f = out->GetPointData()->GetArray("ViewFunction");
  ASSERT_NE(visible, nullptr);
  ASSERT_NE(f, nullptr);
  double u = 0.0;
  int seen = 0;
  for (vtkIdType v = 0; v < out->GetNumberOfPoints(); ++v)
  {
    seen += visible->GetTuple1(v) > 0 ? 1 : 0;
    u += visible->GetTuple1(v) > 0 ? f->GetTuple1(v) : 0.0;
    EXPECT_EQ(f->GetTuple1(v), mesh->GetPointData()->GetArray("LPS")->GetComponent(v, 0));
  }
  EXPECT_GT(seen, 300);
  EXPECT_LT(seen, 1500);
  EXPECT_NEAR(fieldScalar(out, "BestViewScore"), u, 1e-9 * u); // U is the sum of f over the Visible vertices
  EXPECT_EQ(fieldScalar(out, "BestViewAngle"), 30.0);
  const Eigen::Vector3d position = fieldVector(out, "BestViewPosition");
  const Eigen::Vector3d focal = fieldVector(out, "BestViewFocalPoint");
  const Eigen::Vector3d up = fieldVector(out, "BestViewUp");
  double bounds[6];
  mesh->GetBounds(bounds);
  const Eigen::Vector3d centre(
    0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]), 0.5 * (bounds[4] + bounds[5]));
  const double r = 0.5 * Eigen::Vector3d(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]).norm();
  EXPECT_TRUE(focal.isApprox(centre, 1e-12));
  EXPECT_NEAR((position - focal).norm(), r / std::sin(15.0 * Pi / 180.0), 1e-9 * r);
  EXPECT_NEAR(up.norm(), 1.0, 1e-12);
  EXPECT_NEAR(up.dot((position - focal).normalized()), 0.0, 1e-12);

  vtkPolyData* views = selector->GetOutput(1);
  EXPECT_EQ(views->GetNumberOfPoints(), selector->GetViewsEvaluated());
  EXPECT_EQ(views->GetNumberOfVerts(), views->GetNumberOfPoints());
  EXPECT_GT(selector->GetViewsEvaluated(), 42);
  vtkDataArray* scores = views->GetPointData()->GetArray("ViewScore");
  ASSERT_NE(scores, nullptr);
  ASSERT_NE(views->GetPointData()->GetArray("Candidate"), nullptr);
  double best = 0.0;
  for (vtkIdType i = 0; i < views->GetNumberOfPoints(); ++i)
  {
    best = std::max(best, scores->GetTuple1(i));
    double p[3];
    views->GetPoint(i, p);
    EXPECT_NEAR((Eigen::Vector3d(p[0], p[1], p[2]) - centre).norm(), r / std::sin(15.0 * Pi / 180.0), 1e-9 * r);
  }
  EXPECT_EQ(best, fieldScalar(out, "BestViewScore"));
}

TEST(vtkBestViewSelector, RenderedVisibilityAgreesWithTheRayCast)
{
  REQUIRE_DISPLAY();
  // 42 views of each mesh: the rendered Visible array against the exact ray cast from the same eye. One candidate
  // and no refinement make the filter render exactly one view, along +X (the Fibonacci point of a set of 1); the
  // mesh is rotated to bring each direction d of the icosahedron there.
  for (const char* name : { "bunny_npm.off", "teapot_npm.off" })
  {
    vtkSmartPointer<vtkPolyData> mesh = withSignature(name);
    long agree = 0, total = 0, renderedOnly = 0, rayOnly = 0;
    for (const Eigen::Vector3d& d : lps::icosahedronDirections(1))
    {
      auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
      selector->SetNumberOfCandidateViews(1);
      selector->SetNumberOfSeedViews(0);
      selector->SetSearchTolerance(90.0); // above the first refinement step (45°): no refinement
      const Eigen::Matrix3d r = Eigen::Quaterniond::FromTwoVectors(d, Eigen::Vector3d::UnitX()).toRotationMatrix();
      vtkSmartPointer<vtkPolyData> turned = rotated(mesh, r);
      selector->SetInputData(turned);
      selector->Update();
      ASSERT_EQ(selector->GetViewsEvaluated(), 1);
      vtkDataArray* visible = selector->GetOutput()->GetPointData()->GetArray("Visible");
      ASSERT_NE(visible, nullptr);
      const Eigen::Vector3d eye = fieldVector(selector->GetOutput(), "BestViewPosition");
      const lps::RayVisibility rays(positionsOf(turned), trianglesOf(turned));
      const std::vector<unsigned char> exact = rays.visibleFrom(eye);
      for (std::size_t v = 0; v < exact.size(); ++v)
      {
        const bool rendered = visible->GetTuple1(static_cast<vtkIdType>(v)) > 0;
        agree += rendered == (exact[v] != 0) ? 1 : 0;
        renderedOnly += rendered && !exact[v] ? 1 : 0;
        rayOnly += !rendered && exact[v] ? 1 : 0;
        ++total;
      }
    }
    const double agreement = static_cast<double>(agree) / total;
    std::printf("%s: rendered and ray-cast visibility agree on %.2f %% of %ld vertex-views (%ld seen only by the "
                "render, %ld only by the rays)\n",
      name, 100.0 * agreement, total, renderedOnly, rayOnly);
    EXPECT_GE(agreement, 0.98) << name;
  }
}

TEST(vtkBestViewSelector, SearchIsWithinOnePercentOfExhaustive)
{
  REQUIRE_DISPLAY();
  // The default search (42 candidates + 5 seed views + refinement) against 2562 evenly spread views, at 256² pixels
  // to keep the test short (the README's table, at the default 512², has level 30 and more meshes too). The teapot's
  // level-1 f is dominated by poles of 16 coincident vertices seen from narrow cones only: without the seed views
  // the search missed that needle (0.947 at 512²).
  struct Case
  {
    const char* mesh;
    const char* name;
    int function;
    int level;
  };
  for (const Case c : { Case{ "bunny_npm.off", "level 1", vtkBestViewSelector::VIEW_FUNCTION_LEVEL, 1 },
         Case{ "bunny_npm.off", "rank sum", vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM, 1 },
         Case{ "teapot_npm.off", "level 1", vtkBestViewSelector::VIEW_FUNCTION_LEVEL, 1 } })
  {
    vtkSmartPointer<vtkPolyData> mesh = withSignature(c.mesh);
    auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
    selector->SetInputData(mesh);
    selector->SetViewFunction(c.function);
    selector->SetLevel(c.level);
    selector->SetImageSize(256);
    selector->Update();
    const double best = fieldScalar(selector->GetOutput(), "BestViewScore");
    const int views = selector->GetViewsEvaluated();
    const double seconds = selector->GetSearchSeconds();
    selector->ExhaustiveOn();
    selector->Update();
    const double exhaustive = fieldScalar(selector->GetOutput(), "BestViewScore");
    EXPECT_EQ(selector->GetViewsEvaluated(), 2562);
    std::printf("%s %s, 256²: U_best/U_exhaustive = %.4f, %d views in %.2f s (exhaustive: %.2f s)\n", c.mesh,
      c.name, best / exhaustive, views, seconds, selector->GetSearchSeconds());
    EXPECT_GE(best, 0.99 * exhaustive) << c.mesh << " " << c.name;
  }
}

TEST(vtkBestViewSelector, RotatingTheInputRotatesTheView)
{
  REQUIRE_DISPLAY();
  // A function with one optimum: on a fine sphere, f(v) = v̂·a, so U(d) sums f over the cap seen from d, largest
  // when that cap is centred on a (the negative values beyond a's equator punish looking elsewhere). Rotating the
  // mesh (and so f) by R must turn the chosen direction d into R·d. Near the top, U is flat (it falls with the
  // square of the angle), so the directions are compared loosely and the scores tightly. Measured: d is 2.8° from
  // a, the rotated answer 4.1° from R·d; U = 1970.12 and 1969.89; U of the rotated mesh from R·d 1967.01 (its
  // camera model differs a little: the bounding box of a turned mesh is not the turned bounding box).
  auto source = vtkSmartPointer<vtkSphereSource>::New();
  source->SetThetaResolution(120);
  source->SetPhiResolution(60);
  source->Update();
  vtkSmartPointer<vtkPolyData> sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  const Eigen::Vector3d a = Eigen::Vector3d(0.3, 0.5, 0.81).normalized();
  auto f = vtkSmartPointer<vtkDoubleArray>::New();
  f->SetName("Towards");
  f->SetNumberOfTuples(sphere->GetNumberOfPoints());
  for (vtkIdType v = 0; v < sphere->GetNumberOfPoints(); ++v)
  {
    Eigen::Vector3d p;
    sphere->GetPoint(v, p.data());
    f->SetValue(v, p.normalized().dot(a));
  }
  sphere->GetPointData()->AddArray(f);
  const Eigen::Matrix3d r = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1.0, -2.0, 0.5).normalized()).toRotationMatrix();

  const auto run = [&](vtkPolyData* input, int candidates, double tolerance, double& score) {
    auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
    selector->SetInputData(input);
    selector->SetViewFunction(vtkBestViewSelector::VIEW_FUNCTION_ARRAY);
    selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Towards");
    selector->SetNumberOfCandidateViews(candidates);
    selector->SetSearchTolerance(tolerance);
    selector->Update();
    score = fieldScalar(selector->GetOutput(), "BestViewScore");
    return Eigen::Vector3d(fieldVector(selector->GetOutput(), "BestViewPosition") -
      fieldVector(selector->GetOutput(), "BestViewFocalPoint"));
  };
  double score = 0.0, turnedScore = 0.0, atRd = 0.0;
  const Eigen::Vector3d d = run(sphere, 42, 0.5, score);
  vtkSmartPointer<vtkPolyData> turned = rotated(sphere, r);
  const Eigen::Vector3d turnedD = run(turned, 42, 0.5, turnedScore);
  // U of the rotated mesh from R·d: one view (+X, the Fibonacci set of 1, no refinement) of the rotated mesh turned
  // once more, by Q, so that R·d lands on +X.
  const Eigen::Matrix3d q = Eigen::Quaterniond::FromTwoVectors(r * d, Eigen::Vector3d::UnitX()).toRotationMatrix();
  run(rotated(turned, q), 1, 90.0, atRd);
  std::printf("best direction %.2f deg from a; rotated input: %.2f deg from R·d; U %.7g and %.7g; from R·d %.7g\n",
    angleDegrees(d, a), angleDegrees(turnedD, r * d), score, turnedScore, atRd);
  EXPECT_NEAR(turnedScore, score, 0.001 * score);
  EXPECT_GE(atRd, 0.995 * turnedScore);
  EXPECT_LT(angleDegrees(d, a), 6.0);
  EXPECT_LT(angleDegrees(turnedD, r * d), 6.0);
}
