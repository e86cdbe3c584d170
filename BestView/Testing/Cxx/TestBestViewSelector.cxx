// vtkBestViewSelector: bad inputs, the rendered visibility against the exact ray cast, the search against the
// exhaustive reference, rotation covariance, and the choice between the two visibility rules. Most of these tests
// render offscreen: they need an X display (ctest runs them under xvfb-run with the X-display lock); without one
// they are skipped.
#include "vtkBestViewSelector.h"
#include "vtkLaplacianPyramidSignature.h"

#include "RayVisibility.h"
#include "ViewSphere.h"
#include "lpsBadInputCases.h"
#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkCellArrayIterator.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkQuadricDecimation.h>
#include <vtkSMPTools.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool haveDisplay()
{
  const char* display = std::getenv("DISPLAY");
  return display && *display;
}

#define REQUIRE_DISPLAY()                                                                                              \
  if (!haveDisplay())                                                                                                  \
  {                                                                                                                    \
    GTEST_SKIP() << "no X display: run under xvfb-run -a";                                                             \
  }

/// A bundled mesh with its 3DLPS (30 levels).
vtkSmartPointer<vtkPolyData> withSignature(const std::string& name)
{
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  signature->RobustOff(); // the paper's mode (Robust is the default)
  signature->SetInputData(readBundled(name));
  signature->Update();
  vtkSmartPointer<vtkPolyData> mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->DeepCopy(signature->GetOutput());
  return mesh;
}

/// A bundled mesh decimated (vtkQuadricDecimation) to about `vertices` vertices, with its 3DLPS (30 levels).
vtkSmartPointer<vtkPolyData> decimatedWithSignature(const std::string& name, int vertices)
{
  vtkSmartPointer<vtkPolyData> mesh = readBundled(name);
  auto decimation = vtkSmartPointer<vtkQuadricDecimation>::New();
  decimation->SetInputData(mesh);
  decimation->SetTargetReduction(1.0 - static_cast<double>(vertices) / mesh->GetNumberOfPoints());
  auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
  signature->RobustOff(); // the paper's mode (Robust is the default)
  signature->SetInputConnection(decimation->GetOutputPort());
  signature->Update();
  vtkSmartPointer<vtkPolyData> result = vtkSmartPointer<vtkPolyData>::New();
  result->DeepCopy(signature->GetOutput());
  return result;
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

/// U under the exact rule: Σ f over the vertices that the ray cast sees from eye.
double exactScore(const lps::RayVisibility& rays, const Eigen::Vector3d& eye, vtkDataArray* f)
{
  const std::vector<unsigned char> visible = rays.visibleFrom(eye);
  double u = 0.0;
  for (std::size_t v = 0; v < visible.size(); ++v)
  {
    u += visible[v] ? f->GetTuple1(static_cast<vtkIdType>(v)) : 0.0;
  }
  return u;
}

/// RayVisibility's rule with no hierarchy: every triangle tested, with the same arithmetic (Möller–Trumbore, edges
/// b − a and c − a, barycentric slack 1e-9, hits at 0 < t < 1 − 1e-7).
std::vector<unsigned char> bruteForceVisibility(
  const lps::Points& p, const lps::Triangles& t, const Eigen::Vector3d& eye)
{
  std::vector<unsigned char> onSurface(static_cast<std::size_t>(p.rows()), 0), visible(onSurface.size(), 0);
  for (Eigen::Index i = 0; i < t.rows(); ++i)
  {
    for (int k = 0; k < 3; ++k)
    {
      onSurface[static_cast<std::size_t>(t(i, k))] = 1;
    }
  }
  const double slack = 1e-9, tMax = 1.0 - 1e-7;
  for (Eigen::Index v = 0; v < p.rows(); ++v)
  {
    const Eigen::Vector3d direction = p.row(v).transpose() - eye;
    bool blocked = false;
    for (Eigen::Index i = 0; i < t.rows() && !blocked; ++i)
    {
      if (t(i, 0) == v || t(i, 1) == v || t(i, 2) == v)
      {
        continue;
      }
      const Eigen::Vector3d a = p.row(t(i, 0)).transpose();
      const Eigen::Vector3d e1 = Eigen::Vector3d(p.row(t(i, 1)).transpose()) - a;
      const Eigen::Vector3d e2 = Eigen::Vector3d(p.row(t(i, 2)).transpose()) - a;
      const Eigen::Vector3d q = direction.cross(e2);
      const double det = e1.dot(q);
      if (det == 0.0)
      {
        continue;
      }
      const double inverse = 1.0 / det;
      const Eigen::Vector3d s = eye - a;
      const double u = s.dot(q) * inverse;
      if (u < -slack || u > 1.0 + slack)
      {
        continue;
      }
      const Eigen::Vector3d r = s.cross(e1);
      const double w = direction.dot(r) * inverse;
      if (w < -slack || u + w > 1.0 + slack)
      {
        continue;
      }
      const double hit = e2.dot(r) * inverse;
      blocked = hit > 0.0 && hit < tMax;
    }
    visible[static_cast<std::size_t>(v)] = onSurface[static_cast<std::size_t>(v)] && !blocked ? 1 : 0;
  }
  return visible;
}

/// Restores DISPLAY when it goes out of scope.
class DisplayUnset
{
public:
  DisplayUnset()
  {
    const char* display = std::getenv("DISPLAY");
    this->Saved = display ? display : "";
    this->Had = display != nullptr;
    unsetenv("DISPLAY");
  }
  ~DisplayUnset()
  {
    if (this->Had)
    {
      setenv("DISPLAY", this->Saved.c_str(), 1);
    }
  }

private:
  std::string Saved;
  bool Had = false;
};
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
      selector->SetVisibility(vtkBestViewSelector::VISIBILITY_ID_BUFFER);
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
  // The default search (42 candidates + 5 seed views + refinement) against 2562 evenly spread views, both under the
  // ID buffer, at 256² pixels to keep the test short (Documentation/bestview.md's table, at the default 512², has level
  // 30 and more meshes too). The teapot's level-1 f is dominated by poles of 16 coincident vertices seen from narrow
  // cones only: without the seed views the search missed that needle (0.947 at 512²).
  struct Case
  {
    const char* mesh;
    const char* name;
    int function;
    int level;
  };
  // Both ways: views from above (the default; the exhaustive set then keeps its upper half) and the whole sphere.
  for (const bool above : { true, false })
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
      selector->SetVisibility(vtkBestViewSelector::VISIBILITY_ID_BUFFER);
      selector->SetViewsFromAbove(above);
      selector->Update();
      const double best = fieldScalar(selector->GetOutput(), "BestViewScore");
      const int views = selector->GetViewsEvaluated();
      const double seconds = selector->GetSearchSeconds();
      selector->ExhaustiveOn();
      selector->Update();
      const double exhaustive = fieldScalar(selector->GetOutput(), "BestViewScore");
      if (above)
      {
        // The 2562 directions with d·up >= 0: half the sphere and the equator's.
        EXPECT_GE(selector->GetViewsEvaluated(), 1281);
        EXPECT_LT(selector->GetViewsEvaluated(), 1400);
      }
      else
      {
        EXPECT_EQ(selector->GetViewsEvaluated(), 2562);
      }
      std::printf("%s %s, %s, 256²: U_best/U_exhaustive = %.4f, %d views in %.2f s (exhaustive: %.2f s)\n", c.mesh,
        c.name, above ? "from above" : "whole sphere", best / exhaustive, views, seconds, selector->GetSearchSeconds());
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

TEST(vtkBestViewSelector, VisibilityIsClampedAndAutomaticDependsOnTheVertexCount)
{
  auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
  EXPECT_EQ(selector->GetVisibility(), vtkBestViewSelector::VISIBILITY_AUTOMATIC);
  EXPECT_EQ(selector->GetVisibilityUsed(), 0);
  selector->SetVisibility(7);
  EXPECT_EQ(selector->GetVisibility(), vtkBestViewSelector::VISIBILITY_RAY_CAST);
  selector->SetVisibility(-1);
  EXPECT_EQ(selector->GetVisibility(), vtkBestViewSelector::VISIBILITY_AUTOMATIC);
  const vtkIdType limit = vtkBestViewSelector::RayCastVertexLimit();
  EXPECT_EQ(vtkBestViewSelector::ResolveVisibility(vtkBestViewSelector::VISIBILITY_AUTOMATIC, limit),
    vtkBestViewSelector::VISIBILITY_RAY_CAST);
  EXPECT_EQ(vtkBestViewSelector::ResolveVisibility(vtkBestViewSelector::VISIBILITY_AUTOMATIC, limit + 1),
    vtkBestViewSelector::VISIBILITY_ID_BUFFER);
  for (const int rule : { vtkBestViewSelector::VISIBILITY_ID_BUFFER, vtkBestViewSelector::VISIBILITY_RAY_CAST })
  {
    EXPECT_EQ(vtkBestViewSelector::ResolveVisibility(rule, 3), rule);
    EXPECT_EQ(vtkBestViewSelector::ResolveVisibility(rule, 100 * limit), rule);
  }
}

TEST(vtkBestViewSelector, TheRayCastHierarchyGivesTheBruteForceAnswer)
{
  // The hierarchy only skips triangles whose box the segment misses, so its answer is the loop over all triangles,
  // bit for bit: from the 12 icosahedron directions at the camera distance, and from eyes close to the surface
  // (inside the bounding box), where the segments are short and graze many boxes.
  for (const char* name : { "bunny_npm.off", "teapot_npm.off" })
  {
    vtkSmartPointer<vtkPolyData> mesh = readBundled(name);
    const lps::Points p = positionsOf(mesh);
    const lps::Triangles t = trianglesOf(mesh);
    const lps::RayVisibility rays(p, t);
    const lps::CameraModel model = lps::cameraModelOf(p, 30.0);
    std::vector<Eigen::Vector3d> eyes;
    for (const Eigen::Vector3d& d : lps::icosahedronDirections(0))
    {
      eyes.push_back(model.position(d));
      eyes.push_back(model.centre + 0.6 * model.radius * d);
    }
    long differ = 0, seen = 0;
    for (const Eigen::Vector3d& eye : eyes)
    {
      const std::vector<unsigned char> fast = rays.visibleFrom(eye), slow = bruteForceVisibility(p, t, eye);
      for (std::size_t v = 0; v < fast.size(); ++v)
      {
        differ += fast[v] != slow[v] ? 1 : 0;
        seen += fast[v];
      }
    }
    EXPECT_EQ(differ, 0) << name;
    EXPECT_GT(seen, 0) << name;
  }
}

TEST(vtkBestViewSelector, AutomaticVisibilityFindsTheExactOptimumOnCoarseMeshes)
{
  REQUIRE_DISPLAY(); // the ID-buffer run renders; the ray cast does not
  // The view the ID buffer chose (512², the default search) against the best exact U of the 2562 exhaustive views:
  // on the bundled teapot (792 vertices), f = rank sum, 0.918; on the bunny decimated to 501 vertices 0.976. The
  // ID buffer misses silhouette vertices, on a coarse mesh a large share of U, so its landscape peaks elsewhere.
  // Automatic ray-casts such meshes and must come within 1 % of the exact optimum (measured 1.0000 on all three).
  struct Case
  {
    const char* mesh;
    const char* name;
    int function;
    int decimateTo; ///< 0: as bundled
  };
  for (const Case c : { Case{ "teapot_npm.off", "rank sum", vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM, 0 },
         Case{ "teapot_npm.off", "level 1", vtkBestViewSelector::VIEW_FUNCTION_LEVEL, 0 },
         Case{ "bunny_npm.off", "rank sum", vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM, 500 } })
  {
    vtkSmartPointer<vtkPolyData> mesh =
      c.decimateTo > 0 ? decimatedWithSignature(c.mesh, c.decimateTo) : withSignature(c.mesh);
    const lps::RayVisibility rays(positionsOf(mesh), trianglesOf(mesh));
    const auto run = [&](int visibility, bool exhaustive, double& exact) {
      auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
      MessageCatcher messages(selector);
      selector->SetInputData(mesh);
      selector->SetViewFunction(c.function);
      selector->SetVisibility(visibility);
      selector->SetExhaustive(exhaustive);
      selector->Update();
      EXPECT_TRUE(messages.Errors.empty()) << c.mesh;
      vtkPolyData* out = selector->GetOutput();
      exact = exactScore(rays, fieldVector(out, "BestViewPosition"), out->GetPointData()->GetArray("ViewFunction"));
      EXPECT_EQ(fieldScalar(out, "BestViewVisibility"), selector->GetVisibilityUsed());
      if (selector->GetVisibilityUsed() == vtkBestViewSelector::VISIBILITY_RAY_CAST)
      {
        EXPECT_NEAR(fieldScalar(out, "BestViewScore"), exact, 1e-9 * exact); // the score is the exact U
      }
      return selector->GetVisibilityUsed();
    };
    double optimum = 0.0, automatic = 0.0, idBuffer = 0.0;
    EXPECT_EQ(run(vtkBestViewSelector::VISIBILITY_RAY_CAST, true, optimum), vtkBestViewSelector::VISIBILITY_RAY_CAST);
    EXPECT_EQ(
      run(vtkBestViewSelector::VISIBILITY_AUTOMATIC, false, automatic), vtkBestViewSelector::VISIBILITY_RAY_CAST);
    EXPECT_EQ(
      run(vtkBestViewSelector::VISIBILITY_ID_BUFFER, false, idBuffer), vtkBestViewSelector::VISIBILITY_ID_BUFFER);
    std::printf("%s (%lld vertices) %s: exact U of the chosen view / exact optimum of 2562 views: automatic (ray "
                "cast) %.4f, ID buffer %.4f\n",
      c.mesh, static_cast<long long>(mesh->GetNumberOfPoints()), c.name, automatic / optimum, idBuffer / optimum);
    EXPECT_GE(automatic, 0.99 * optimum) << c.mesh << " " << c.name;
  }
}

TEST(vtkBestViewSelector, AboveTheLimitAutomaticIsTheIdBuffer)
{
  REQUIRE_DISPLAY();
  // A sphere of 7142 vertices (> RayCastVertexLimit): Automatic renders, and gives exactly what ID_BUFFER gives.
  auto source = vtkSmartPointer<vtkSphereSource>::New();
  source->SetThetaResolution(120);
  source->SetPhiResolution(60);
  source->Update();
  vtkSmartPointer<vtkPolyData> sphere = vtkSmartPointer<vtkPolyData>::New();
  sphere->DeepCopy(source->GetOutput());
  ASSERT_GT(sphere->GetNumberOfPoints(), vtkBestViewSelector::RayCastVertexLimit());
  auto f = vtkSmartPointer<vtkDoubleArray>::New();
  f->SetName("Height");
  f->SetNumberOfTuples(sphere->GetNumberOfPoints());
  for (vtkIdType v = 0; v < sphere->GetNumberOfPoints(); ++v)
  {
    f->SetValue(v, sphere->GetPoint(v)[1] + 1.0);
  }
  sphere->GetPointData()->AddArray(f);
  std::vector<std::vector<double>> runs;
  for (const int visibility : { vtkBestViewSelector::VISIBILITY_AUTOMATIC, vtkBestViewSelector::VISIBILITY_ID_BUFFER })
  {
    auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
    selector->SetInputData(sphere);
    selector->SetViewFunction(vtkBestViewSelector::VIEW_FUNCTION_ARRAY);
    selector->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Height");
    selector->SetNumberOfCandidateViews(12);
    selector->SetNumberOfSeedViews(0);
    selector->SetImageSize(128);
    selector->SetVisibility(visibility);
    selector->Update();
    EXPECT_EQ(selector->GetVisibilityUsed(), vtkBestViewSelector::VISIBILITY_ID_BUFFER);
    vtkPolyData* out = selector->GetOutput();
    EXPECT_EQ(fieldScalar(out, "BestViewVisibility"), vtkBestViewSelector::VISIBILITY_ID_BUFFER);
    runs.emplace_back();
    for (const char* name : { "BestViewPosition", "BestViewUp" })
    {
      const Eigen::Vector3d v = fieldVector(out, name);
      runs.back().insert(runs.back().end(), v.data(), v.data() + 3);
    }
    runs.back().push_back(fieldScalar(out, "BestViewScore"));
    vtkDataArray* visible = out->GetPointData()->GetArray("Visible");
    ASSERT_NE(visible, nullptr);
    for (vtkIdType v = 0; v < visible->GetNumberOfTuples(); ++v)
    {
      runs.back().push_back(visible->GetTuple1(v));
    }
  }
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(vtkBestViewSelector, TheRayCastNeedsNoDisplayTheIdBufferSaysSo)
{
  vtkSmartPointer<vtkPolyData> mesh = withSignature("sphere.off");
  const DisplayUnset noDisplay;
  auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
  MessageCatcher messages(selector);
  selector->SetInputData(mesh);
  selector->SetNumberOfCandidateViews(12);
  selector->Update(); // 162 vertices: Automatic ray-casts
  ASSERT_TRUE(messages.Errors.empty()) << messages.Errors.front();
  EXPECT_EQ(selector->GetVisibilityUsed(), vtkBestViewSelector::VISIBILITY_RAY_CAST);
  EXPECT_EQ(fieldScalar(selector->GetOutput(), "BestViewVisibility"), vtkBestViewSelector::VISIBILITY_RAY_CAST);
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), mesh->GetNumberOfPoints());
  EXPECT_GT(fieldScalar(selector->GetOutput(), "BestViewScore"), 0.0);
  selector->SetVisibility(vtkBestViewSelector::VISIBILITY_ID_BUFFER);
  selector->Update();
  EXPECT_TRUE(messages.errorContains("needs an X display"));
  EXPECT_EQ(selector->GetOutput()->GetNumberOfPoints(), 0);
}

TEST(vtkBestViewSelector, EveryBadMeshEndsTheSameUnderBothRules)
{
  REQUIRE_DISPLAY();
  // TestBestViewBadInputs.cxx runs the bad meshes with the default rule, which ray-casts these small meshes; the
  // ID buffer must read them the same way (computed, empty with a warning, or an error).
  using namespace badinputs;
  for (const MeshCase& meshCase : meshCases())
  {
    Mesh input = meshCase.make();
    addArrays(input, "LPS");
    Outcome outcomes[2];
    int k = 0;
    for (const int visibility : { vtkBestViewSelector::VISIBILITY_ID_BUFFER, vtkBestViewSelector::VISIBILITY_RAY_CAST })
    {
      auto filter = vtkSmartPointer<vtkBestViewSelector>::New();
      filter->SetNumberOfCandidateViews(12);
      filter->SetSearchTolerance(20.0);
      filter->SetImageSize(64);
      filter->SetLevel(2);
      filter->SetVisibility(visibility);
      outcomes[k++] = runAndCheck(filter, input, "Visible", meshCase.name).outcome;
    }
    EXPECT_EQ(outcomes[0], outcomes[1]) << meshCase.name << ": " << outcomeName(outcomes[0]) << " with the ID buffer, "
                                        << outcomeName(outcomes[1]) << " with the ray cast";
  }
}

TEST(vtkBestViewSelector, TheRayCastAgreesBitForBitOnOneAndTwoThreads)
{
  // The teapot (792 vertices) is ray-cast by default; its rays and the seed stage's run through vtkSMPTools.
  vtkSmartPointer<vtkPolyData> mesh = withSignature("teapot_npm.off");
  std::vector<std::vector<double>> runs;
  for (const char* backend : { "Sequential", "STDThread" })
  {
    vtkSMPTools::SetBackend(backend);
    vtkSMPTools::Initialize(2);
    auto selector = vtkSmartPointer<vtkBestViewSelector>::New();
    selector->SetInputData(mesh);
    selector->SetViewFunction(vtkBestViewSelector::VIEW_FUNCTION_RANK_SUM);
    selector->Update();
    EXPECT_EQ(selector->GetVisibilityUsed(), vtkBestViewSelector::VISIBILITY_RAY_CAST);
    vtkPolyData* out = selector->GetOutput();
    runs.emplace_back();
    for (const char* name : { "BestViewPosition", "BestViewUp" })
    {
      const Eigen::Vector3d v = fieldVector(out, name);
      runs.back().insert(runs.back().end(), v.data(), v.data() + 3);
    }
    runs.back().push_back(fieldScalar(out, "BestViewScore"));
    vtkDataArray* visible = out->GetPointData()->GetArray("Visible");
    ASSERT_NE(visible, nullptr);
    for (vtkIdType v = 0; v < visible->GetNumberOfTuples(); ++v)
    {
      runs.back().push_back(visible->GetTuple1(v));
    }
    vtkDataArray* scores = selector->GetOutput(1)->GetPointData()->GetArray("ViewScore");
    for (vtkIdType i = 0; i < scores->GetNumberOfTuples(); ++i)
    {
      runs.back().push_back(scores->GetTuple1(i));
    }
  }
  vtkSMPTools::SetBackend("Sequential");
  EXPECT_EQ(runs[0], runs[1]);
}
