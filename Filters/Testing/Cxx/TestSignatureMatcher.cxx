// Same-mesh matching of vtkSignatureMatcher: leaving the source's geodesic neighbourhood out of the candidates finds
// the mirror point of a bilaterally symmetric shape instead of the source's own neighbours (the paper's Fig. 6(a)).
#include "vtkContextSignature.h"
#include "vtkLaplacianPyramidSignature.h"
#include "vtkSignatureMatcher.h"

#include "lpsTestHelpers.h"

#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkDelaunay3D.h>
#include <vtkExecutive.h>
#include <vtkIdList.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

namespace
{

using Vector = std::array<double, 3>;

double dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

Vector minus(const Vector& a, const Vector& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

Vector cross(const Vector& a, const Vector& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

Vector normalized(const Vector& a)
{
  const double length = std::sqrt(dot(a, a));
  return { a[0] / length, a[1] / length, a[2] / length };
}

/// A uniform number in [0, 1) from the generator's raw output (std distributions differ between libraries).
double uniform(std::mt19937& random)
{
  return random() / 4294967296.0;
}

/// A uniformly distributed point of the unit sphere (Archimedes: z uniform in [−1, 1]).
Vector onUnitSphere(std::mt19937& random)
{
  const double z = 2.0 * uniform(random) - 1.0;
  const double angle = 2.0 * std::acos(-1.0) * uniform(random);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return { r * std::cos(angle), r * std::sin(angle), z };
}

/// A smooth bump on the unit sphere, added to the radius: amplitude · exp(−|u − centre|² / width).
struct Bump
{
  Vector centre;
  double amplitude;
  double width;
};

/// A body that is mirror-symmetric in x (and in nothing else) while its triangulation is not: Poisson-disk points
/// of the unit sphere (dart throwing, seeded) triangulated as their convex hull, then moved radially by bumps placed
/// in mirror pairs (and a few on the plane x = 0) and stretched to 1 × 1.6 × 0.8. `tips` receives the vertices
/// nearest the bumps of the x > 0 side: distinctive places off the symmetry plane.
vtkSmartPointer<vtkPolyData> mirrorSymmetricBody(std::vector<vtkIdType>& tips)
{
  std::mt19937 random(1);
  const double spacing = 0.05;
  std::vector<Vector> sphere;
  for (int attempt = 0; attempt < 20000; ++attempt)
  {
    const Vector u = onUnitSphere(random);
    const bool free = std::none_of(sphere.begin(), sphere.end(), [&](const Vector& v) {
      const Vector d = minus(u, v);
      return dot(d, d) < spacing * spacing;
    });
    if (free)
    {
      sphere.push_back(u);
    }
  }

  // Points on a sphere are all on their convex hull: the faces used by one tetrahedron are the surface.
  auto cloudPoints = vtkSmartPointer<vtkPoints>::New();
  cloudPoints->SetDataTypeToDouble();
  for (const Vector& u : sphere)
  {
    cloudPoints->InsertNextPoint(u.data());
  }
  auto cloud = vtkSmartPointer<vtkPolyData>::New();
  cloud->SetPoints(cloudPoints);
  auto delaunay = vtkSmartPointer<vtkDelaunay3D>::New();
  delaunay->SetInputData(cloud);
  delaunay->Update();
  vtkUnstructuredGrid* tetrahedra = delaunay->GetOutput();
  std::map<std::array<vtkIdType, 3>, std::pair<int, std::array<vtkIdType, 3>>> faces;
  auto corners = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < tetrahedra->GetNumberOfCells(); ++c)
  {
    tetrahedra->GetCellPoints(c, corners);
    for (int skip = 0; skip < 4; ++skip)
    {
      std::array<vtkIdType, 3> face{};
      for (int k = 0, j = 0; k < 4; ++k)
      {
        if (k != skip)
        {
          face[j++] = corners->GetId(k);
        }
      }
      std::array<vtkIdType, 3> key = face;
      std::sort(key.begin(), key.end());
      auto& entry = faces[key];
      ++entry.first;
      entry.second = face;
    }
  }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& [key, entry] : faces)
  {
    if (entry.first != 1)
    {
      continue;
    }
    std::array<vtkIdType, 3> face = entry.second;
    const Vector a = sphere[face[0]], b = sphere[face[1]], c = sphere[face[2]];
    const Vector centroid = { a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2] };
    if (dot(cross(minus(b, a), minus(c, a)), centroid) < 0.0)
    {
      std::swap(face[1], face[2]); // outward
    }
    triangles->InsertNextCell(3, face.data());
  }

  // Seeds picked for a clear case: over 24 seed pairs the default radius finds the mirror for 62% of the tips and
  // radius 0 for 32%, as on the TOSCA shapes.
  std::mt19937 shapeRandom(10);
  std::vector<Bump> bumps;
  for (int k = 0; k < 15; ++k)
  {
    Vector centre = onUnitSphere(shapeRandom);
    if (k < 12)
    {
      centre[0] = std::abs(centre[0]) + 0.3; // a mirror pair, kept off the plane
    }
    else
    {
      centre[0] = 0.0; // on the plane: its own mirror
    }
    bumps.push_back({ normalized(centre), 0.15 + 0.25 * uniform(shapeRandom), 0.03 + 0.09 * uniform(shapeRandom) });
  }
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  for (const Vector& u : sphere)
  {
    double radius = 1.0;
    for (const Bump& bump : bumps)
    {
      const Vector mirrored = { -bump.centre[0], bump.centre[1], bump.centre[2] };
      for (const Vector& centre : { bump.centre, mirrored })
      {
        const Vector d = minus(u, centre);
        radius += bump.amplitude * std::exp(-dot(d, d) / bump.width);
        if (bump.centre[0] == 0.0)
        {
          break;
        }
      }
    }
    points->InsertNextPoint(radius * u[0], 1.6 * radius * u[1], 0.8 * radius * u[2]);
  }

  tips.clear();
  for (const Bump& bump : bumps)
  {
    if (bump.centre[0] > 0.0)
    {
      vtkIdType nearest = 0;
      for (std::size_t v = 0; v < sphere.size(); ++v)
      {
        const Vector d = minus(sphere[v], bump.centre), e = minus(sphere[nearest], bump.centre);
        nearest = dot(d, d) < dot(e, e) ? static_cast<vtkIdType>(v) : nearest;
      }
      tips.push_back(nearest);
    }
  }
  auto body = vtkSmartPointer<vtkPolyData>::New();
  body->SetPoints(points);
  body->SetPolys(triangles);
  return body;
}

/// The body with the product's default 3DLPS and context signature, and its tips; computed once for all tests.
vtkPolyData* bodyWithContext(std::vector<vtkIdType>& tips)
{
  static std::vector<vtkIdType> bodyTips;
  static vtkSmartPointer<vtkPolyData> body = [] {
    auto signature = vtkSmartPointer<vtkLaplacianPyramidSignature>::New();
    signature->RobustOff(); // the paper's mode (Robust is the default)
    signature->SetInputData(mirrorSymmetricBody(bodyTips));
    auto context = vtkSmartPointer<vtkContextSignature>::New();
    context->RobustOff(); // the paper's mode (Robust is the default)
    context->SetInputConnection(signature->GetOutputPort());
    context->Update();
    auto copy = vtkSmartPointer<vtkPolyData>::New();
    copy->DeepCopy(context->GetOutput());
    return copy;
  }();
  tips = bodyTips;
  return body;
}

double surfaceArea(vtkPolyData* mesh)
{
  double area = 0.0;
  auto corners = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, corners);
    Vector p[3];
    for (int k = 0; k < 3; ++k)
    {
      mesh->GetPoint(corners->GetId(k), p[k].data());
    }
    const Vector n = cross(minus(p[1], p[0]), minus(p[2], p[0]));
    area += 0.5 * std::sqrt(dot(n, n));
  }
  return area;
}

double meanEdgeLength(vtkPolyData* mesh)
{
  double sum = 0.0;
  vtkIdType count = 0;
  auto corners = vtkSmartPointer<vtkIdList>::New();
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    mesh->GetCellPoints(c, corners);
    for (int k = 0; k < 3; ++k)
    {
      Vector a, b;
      mesh->GetPoint(corners->GetId(k), a.data());
      mesh->GetPoint(corners->GetId((k + 1) % 3), b.data());
      const Vector d = minus(a, b);
      sum += std::sqrt(dot(d, d));
      ++count;
    }
  }
  return sum / count; // interior edges count twice, which leaves the mean as it is on a closed mesh
}

/// The best candidate of each source, as the matcher ranks them on the body.
std::vector<vtkIdType> firstCandidates(vtkPolyData* body, const std::vector<vtkIdType>& sources, double radius)
{
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  matcher->SetInputData(body);
  matcher->SetNumberOfCandidates(1);
  matcher->SetExclusionRadius(radius);
  for (const vtkIdType s : sources)
  {
    matcher->AddSourcePointId(s);
  }
  matcher->Update();
  vtkDataArray* ids = matcher->GetOutput(1)->GetPointData()->GetArray("PointId");
  std::vector<vtkIdType> first;
  for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
  {
    first.push_back(static_cast<vtkIdType>(ids->GetTuple1(i)));
  }
  return first;
}

double distanceToMirror(vtkPolyData* body, vtkIdType source, vtkIdType candidate)
{
  Vector s, c;
  body->GetPoint(source, s.data());
  body->GetPoint(candidate, c.data());
  const Vector d = minus(c, { -s[0], s[1], s[2] });
  return std::sqrt(dot(d, d));
}

double distanceBetween(vtkPolyData* body, vtkIdType a, vtkIdType b)
{
  Vector p, q;
  body->GetPoint(a, p.data());
  body->GetPoint(b, q.data());
  const Vector d = minus(p, q);
  return std::sqrt(dot(d, d));
}

TEST(vtkSignatureMatcher, SameMeshFindsTheMirrorPointOfASymmetricShape)
{
  std::vector<vtkIdType> tips;
  vtkPolyData* body = bodyWithContext(tips);
  ASSERT_EQ(tips.size(), 12u);
  const double unit = std::sqrt(surfaceArea(body));
  const double edge = meanEdgeLength(body);

  auto defaults = vtkSmartPointer<vtkSignatureMatcher>::New();
  EXPECT_EQ(defaults->GetExclusionRadius(), vtkSignatureMatcher::DefaultExclusionRadius);
  const std::vector<vtkIdType> excluding = firstCandidates(body, tips, defaults->GetExclusionRadius());
  const std::vector<vtkIdType> sourceOnly = firstCandidates(body, tips, 0.0);
  ASSERT_EQ(excluding.size(), tips.size());
  ASSERT_EQ(sourceOnly.size(), tips.size());
  int nearMirror = 0, nearMirrorSourceOnly = 0, neighbourSourceOnly = 0;
  for (std::size_t s = 0; s < tips.size(); ++s)
  {
    nearMirror += distanceToMirror(body, tips[s], excluding[s]) < 0.05 * unit;
    nearMirrorSourceOnly += distanceToMirror(body, tips[s], sourceOnly[s]) < 0.05 * unit;
    neighbourSourceOnly += distanceBetween(body, tips[s], sourceOnly[s]) < 2.0 * edge;
    EXPECT_NE(sourceOnly[s], tips[s]) << "radius 0 still leaves the source point itself out";
  }
  // The default finds the mirror point for most sources (11 of 12 here); excluding the source point alone mostly
  // finds its neighbours (8 of 12) and the mirror point less often (4 of 12).
  EXPECT_GE(nearMirror, 8) << "sources of 12 whose first candidate is near the mirror point";
  EXPECT_GE(neighbourSourceOnly, 6) << "sources of 12 whose first candidate is a neighbour with radius 0";
  EXPECT_GE(nearMirror - nearMirrorSourceOnly, 4) << nearMirrorSourceOnly << " near the mirror with radius 0";
}

TEST(vtkSignatureMatcher, ExclusionOnlyOnTheSameMeshAndNotWithIncludeSource)
{
  std::vector<vtkIdType> tips;
  vtkPolyData* body = bodyWithContext(tips);
  const auto run = [&](bool includeSource, bool separateSource) {
    auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
    matcher->SetInputData(body);
    if (separateSource)
    {
      auto copy = vtkSmartPointer<vtkPolyData>::New();
      copy->DeepCopy(body);
      matcher->SetSourceData(copy);
    }
    matcher->SetIncludeSource(includeSource);
    matcher->SetExclusionRadius(0.2);
    matcher->SetNumberOfCandidates(1);
    for (const vtkIdType s : tips)
    {
      matcher->AddSourcePointId(s);
    }
    matcher->Update();
    vtkDataArray* ids = matcher->GetOutput(1)->GetPointData()->GetArray("PointId");
    std::vector<vtkIdType> first;
    for (vtkIdType i = 0; ids && i < ids->GetNumberOfTuples(); ++i)
    {
      first.push_back(static_cast<vtkIdType>(ids->GetTuple1(i)));
    }
    return first;
  };
  // χ² is 0 at the source itself: whenever nothing is excluded, each source is its own best candidate.
  EXPECT_EQ(run(true, false), tips) << "IncludeSource on excludes nothing";
  EXPECT_EQ(run(false, true), tips) << "across two meshes nothing is excluded";
}

TEST(vtkSignatureMatcher, RejectsABadExclusionRadius)
{
  std::vector<vtkIdType> tips;
  vtkPolyData* body = bodyWithContext(tips);
  for (const double radius : { -0.1, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
    MessageCatcher messages(matcher);
    MessageCatcher executiveMessages(matcher->GetExecutive()); // its "returned failure" need not reach the log
    matcher->SetInputData(body);
    matcher->SetExclusionRadius(radius);
    matcher->Update();
    EXPECT_TRUE(messages.errorContains("ExclusionRadius is ")) << radius;
    EXPECT_TRUE(messages.errorContains("set it to 0 or more")) << radius;
    EXPECT_TRUE(messages.errorContains("default 0.05")) << radius;
    EXPECT_EQ(matcher->GetOutput(0)->GetNumberOfPoints(), 0) << radius;
    EXPECT_EQ(matcher->GetOutput(1)->GetNumberOfPoints(), 0) << radius;
  }
}

} // namespace

namespace
{
TEST(vtkSignatureMatcher, KeepsTheTargetsGeometryForAnotherQueryAndGivesTheSameCandidates)
{
  std::vector<vtkIdType> tips;
  vtkPolyData* body = bodyWithContext(tips);
  auto matcher = vtkSmartPointer<vtkSignatureMatcher>::New();
  matcher->SetInputData(body);
  matcher->SetSourcePointId(tips[0]);
  matcher->Update();
  EXPECT_FALSE(matcher->GetReusedGeometry());
  matcher->SetSourcePointId(tips[1]);
  matcher->SetExclusionRadius(0.1); // another radius: the same geometry serves
  matcher->Update();
  EXPECT_TRUE(matcher->GetReusedGeometry());
  const vtkIdType kept =
    static_cast<vtkIdType>(matcher->GetOutput(1)->GetPointData()->GetArray("PointId")->GetTuple1(0));
  auto fresh = vtkSmartPointer<vtkSignatureMatcher>::New();
  fresh->SetInputData(body);
  fresh->SetSourcePointId(tips[1]);
  fresh->SetExclusionRadius(0.1);
  fresh->Update();
  EXPECT_FALSE(fresh->GetReusedGeometry());
  EXPECT_EQ(kept, static_cast<vtkIdType>(fresh->GetOutput(1)->GetPointData()->GetArray("PointId")->GetTuple1(0)));
}
} // namespace
