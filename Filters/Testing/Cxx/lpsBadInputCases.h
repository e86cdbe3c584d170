// The bad inputs (Documentation/development.md, "What each bad mesh gives"), shared by the filter tests
// (TestBadInputs.cxx) and the best-view tests (TestBestViewBadInputs.cxx, which need the X display): the meshes, made
// in code, and the checks every run of a filter on them must pass.
#pragma once

#include "lpsTestHelpers.h"

#include <vtkAlgorithm.h>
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
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace badinputs
{

using Mesh = vtkSmartPointer<vtkPolyData>;

// ---------------------------------------------------------------------------------------------------------------
// The bad meshes, made in code from the bundled sphere (162 vertices, closed) and a plane.

inline Mesh copyOf(vtkPolyData* mesh)
{
  Mesh copy = Mesh::New();
  copy->DeepCopy(mesh);
  return copy;
}

inline Mesh sphere()
{
  static Mesh bundled = readBundled("sphere.off");
  return copyOf(bundled);
}

inline vtkIdType addPoint(vtkPolyData* mesh, double x, double y, double z)
{
  return mesh->GetPoints()->InsertNextPoint(x, y, z);
}

inline void addTriangle(vtkPolyData* mesh, vtkIdType a, vtkIdType b, vtkIdType c)
{
  const vtkIdType ids[3] = { a, b, c };
  mesh->GetPolys()->InsertNextCell(3, ids);
}

/// The sphere's points with `cells` (vertex or line cells over the points) instead of its triangles.
inline Mesh pointsWith(int cellSize)
{
  Mesh mesh = Mesh::New();
  mesh->SetPoints(sphere()->GetPoints());
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  for (vtkIdType i = 0; i + cellSize <= mesh->GetNumberOfPoints(); i += cellSize)
  {
    const vtkIdType ids[2] = { i, i + 1 };
    cells->InsertNextCell(cellSize, ids);
  }
  if (cellSize == 1)
  {
    mesh->SetVerts(cells);
  }
  else
  {
    mesh->SetLines(cells);
  }
  return mesh;
}

inline Mesh bumpyPlane(bool triangulate)
{
  auto plane = vtkSmartPointer<vtkPlaneSource>::New();
  plane->SetResolution(8, 8);
  plane->Update();
  Mesh mesh = copyOf(plane->GetOutput());
  mesh->GetPointData()->Initialize(); // the plane's normals and texture coordinates: not part of the case
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    p[2] = 0.1 * std::sin(7 * p[0]) * std::cos(5 * p[1]);
    mesh->GetPoints()->SetPoint(i, p);
  }
  if (!triangulate)
  {
    return mesh;
  }
  auto triangles = vtkSmartPointer<vtkTriangleFilter>::New();
  triangles->SetInputData(mesh);
  triangles->Update();
  return copyOf(triangles->GetOutput());
}

inline Mesh scaled(double factor)
{
  Mesh mesh = sphere();
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    double p[3];
    mesh->GetPoint(i, p);
    mesh->GetPoints()->SetPoint(i, factor * p[0], factor * p[1], factor * p[2]);
  }
  return mesh;
}

inline Mesh withPoint5At(double value)
{
  Mesh mesh = sphere();
  mesh->GetPoints()->SetPoint(5, value, 0.0, 0.0);
  return mesh;
}

struct MeshCase
{
  const char* name;
  std::function<Mesh()> make;
};

inline const std::vector<MeshCase>& meshCases()
{
  static const std::vector<MeshCase> cases = {
    { "empty polydata", [] { return Mesh::New(); } },
    { "points, no cells",
      [] {
        Mesh mesh = Mesh::New();
        mesh->SetPoints(sphere()->GetPoints());
        return mesh;
      } },
    { "only vertex cells", [] { return pointsWith(1); } },
    { "only line cells", [] { return pointsWith(2); } },
    { "quads and a pentagon",
      [] {
        Mesh mesh = bumpyPlane(false);
        const vtkIdType a = addPoint(mesh, 0.0, 0.8, 0.0), b = addPoint(mesh, 0.2, 0.7, 0.0);
        const vtkIdType pentagon[5] = { 0, 1, b, a, 9 }; // attached to the plane's first quad
        mesh->GetPolys()->InsertNextCell(5, pentagon);
        return mesh;
      } },
    { "a NaN coordinate", [] { return withPoint5At(std::nan("")); } },
    { "an infinite coordinate", [] { return withPoint5At(std::numeric_limits<double>::infinity()); } },
    { "duplicated vertices",
      [] {
        // Point 0 again, used by one triangle instead of 0: two vertices at one position (an unmerged seam).
        Mesh mesh = sphere();
        double p[3];
        mesh->GetPoint(0, p);
        const vtkIdType copy = addPoint(mesh, p[0], p[1], p[2]);
        vtkIdType size;
        const vtkIdType* ids;
        mesh->GetPolys()->GetCellAtId(0, size, ids);
        std::vector<vtkIdType> replaced(ids, ids + size);
        for (vtkIdType& id : replaced)
        {
          id = id == 0 ? copy : id;
        }
        mesh->GetPolys()->ReplaceCellAtId(0, size, replaced.data());
        return mesh;
      } },
    { "zero-area and needle triangles",
      [] {
        Mesh mesh = sphere();
        addTriangle(mesh, 0, 0, 1); // repeated corner
        double a[3], b[3];
        mesh->GetPoint(0, a);
        mesh->GetPoint(1, b);
        const vtkIdType mid = addPoint(mesh, (a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2);
        addTriangle(mesh, 0, mid, 1); // collinear
        const vtkIdType needle = addPoint(mesh, 3 * a[0], 3 * a[1] + 1e-9, 3 * a[2]);
        addTriangle(mesh, 0, needle, 1); // a long thin sliver
        return mesh;
      } },
    { "non-manifold edge",
      [] {
        Mesh mesh = sphere(); // a fin on an edge of the first triangle: that edge has 3 triangles
        vtkIdType size;
        const vtkIdType* ids;
        mesh->GetPolys()->GetCellAtId(0, size, ids);
        const vtkIdType a = ids[0], b = ids[1];
        double p[3];
        mesh->GetPoint(a, p);
        addTriangle(mesh, a, b, addPoint(mesh, 2 * p[0], 2 * p[1], 2 * p[2]));
        return mesh;
      } },
    { "non-manifold vertex",
      [] {
        Mesh mesh = sphere(); // a closed tetrahedron outside the sphere with point 0 as one of its corners
        double p[3];
        mesh->GetPoint(0, p);
        const vtkIdType a = addPoint(mesh, 1.5 * p[0] + 0.1, 1.5 * p[1], 1.5 * p[2]);
        const vtkIdType b = addPoint(mesh, 1.5 * p[0], 1.5 * p[1] + 0.1, 1.5 * p[2]);
        const vtkIdType c = addPoint(mesh, 1.5 * p[0], 1.5 * p[1], 1.5 * p[2] + 0.1);
        addTriangle(mesh, 0, a, b);
        addTriangle(mesh, 0, b, c);
        addTriangle(mesh, 0, c, a);
        addTriangle(mesh, a, c, b);
        return mesh;
      } },
    { "isolated vertices",
      [] {
        Mesh mesh = sphere();
        addPoint(mesh, 3, 0, 0);
        addPoint(mesh, 0, 3, 0);
        addPoint(mesh, 0, 0, 3);
        return mesh;
      } },
    { "two connected components",
      [] {
        Mesh mesh = sphere();
        const vtkIdType n = mesh->GetNumberOfPoints();
        Mesh other = sphere();
        for (vtkIdType i = 0; i < n; ++i)
        {
          double p[3];
          other->GetPoint(i, p);
          addPoint(mesh, p[0] + 3, p[1], p[2]);
        }
        vtkIdType size;
        const vtkIdType* ids;
        const vtkIdType cells = other->GetNumberOfPolys();
        for (vtkIdType c = 0; c < cells; ++c)
        {
          other->GetPolys()->GetCellAtId(c, size, ids);
          addTriangle(mesh, ids[0] + n, ids[1] + n, ids[2] + n);
        }
        return mesh;
      } },
    { "open surface with boundary", [] { return bumpyPlane(true); } },
    { "3 vertices",
      [] {
        Mesh mesh = Mesh::New();
        mesh->SetPoints(vtkSmartPointer<vtkPoints>::New());
        mesh->SetPolys(vtkSmartPointer<vtkCellArray>::New());
        addPoint(mesh, 0, 0, 0);
        addPoint(mesh, 1, 0, 0);
        addPoint(mesh, 0, 1, 0.2);
        addTriangle(mesh, 0, 1, 2);
        return mesh;
      } },
    { "coordinates of 1e12", [] { return scaled(1e12); } },
    { "coordinates of 1e-12", [] { return scaled(1e-12); } },
  };
  return cases;
}

// ---------------------------------------------------------------------------------------------------------------
// What every run must leave alone, and what it must produce.

/// Every value of every array of a data object's point, cell and field data, and its points, with the MTimes.
struct Snapshot
{
  vtkMTimeType mtime = 0;
  std::map<std::string, std::vector<double>> values;

  explicit Snapshot(vtkPolyData* mesh)
    : mtime(mesh->GetMTime())
  {
    if (mesh->GetPoints())
    {
      this->add("points", mesh->GetPoints()->GetData());
    }
    this->addAll("point ", mesh->GetPointData());
    this->addAll("cell ", mesh->GetCellData());
    this->addAll("field ", mesh->GetFieldData());
  }

  void add(const std::string& name, vtkDataArray* array)
  {
    std::vector<double>& v = this->values[name];
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      v.push_back(array->GetComponent(i / array->GetNumberOfComponents(), i % array->GetNumberOfComponents()));
    }
  }

  void addAll(const std::string& prefix, vtkFieldData* data)
  {
    for (int a = 0; a < data->GetNumberOfArrays(); ++a)
    {
      if (vtkDataArray* array = data->GetArray(a))
      {
        this->add(prefix + (array->GetName() ? array->GetName() : std::to_string(a)), array);
      }
    }
  }

  /// Equal bit for bit (NaN equals NaN).
  bool operator==(const Snapshot& o) const
  {
    if (this->mtime != o.mtime || this->values.size() != o.values.size())
    {
      return false;
    }
    for (const auto& [name, v] : this->values)
    {
      auto it = o.values.find(name);
      if (it == o.values.end() || it->second.size() != v.size() ||
        (!v.empty() && std::memcmp(v.data(), it->second.data(), v.size() * sizeof(double)) != 0))
      {
        return false;
      }
    }
    return true;
  }
};

/// Adds a 4-level stand-in signature (finite, distinct per vertex) as `name`, and the user arrays every filter must
/// pass through: the point array "Temperature" and the cell array "Material".
inline void addArrays(vtkPolyData* mesh, const char* signatureName, int components = 4)
{
  const vtkIdType n = mesh->GetNumberOfPoints();
  auto signature = vtkSmartPointer<vtkDoubleArray>::New();
  signature->SetName(signatureName);
  signature->SetNumberOfComponents(components);
  signature->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int k = 0; k < components; ++k)
    {
      signature->SetComponent(i, k, 1.0 + 0.5 * std::sin(0.37 * static_cast<double>(i) * (k + 1)) + 0.1 * k);
    }
  }
  mesh->GetPointData()->AddArray(signature);
  auto temperature = vtkSmartPointer<vtkDoubleArray>::New();
  temperature->SetName("Temperature");
  temperature->SetNumberOfTuples(n);
  temperature->Fill(3.5);
  mesh->GetPointData()->AddArray(temperature);
  auto material = vtkSmartPointer<vtkIntArray>::New();
  material->SetName("Material");
  material->SetNumberOfTuples(mesh->GetNumberOfCells());
  material->Fill(2);
  mesh->GetCellData()->AddArray(material);
}

/// The message of VTK's "ERROR: In file, line N\nclass (0x...): message\n\n" text, on one line.
inline std::string shortMessage(const std::string& text)
{
  const std::size_t start = text.find("): ");
  std::string message = start == std::string::npos ? text : text.substr(start + 3);
  while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
  {
    message.pop_back();
  }
  for (char& c : message)
  {
    c = c == '\n' || c == '|' ? ' ' : c;
  }
  return message;
}

enum class Outcome
{
  Computed,
  Empty,
  Error
};

inline const char* outcomeName(Outcome o)
{
  return o == Outcome::Computed ? "computed" : (o == Outcome::Empty ? "empty + warning" : "error");
}

/// Non-finite values in the double arrays of `data` that `input` does not have (the ones the filter added).
inline vtkIdType newNonFinite(vtkFieldData* data, vtkFieldData* input)
{
  vtkIdType count = 0;
  for (int a = 0; a < data->GetNumberOfArrays(); ++a)
  {
    auto* array = vtkDoubleArray::SafeDownCast(data->GetArray(a));
    if (!array || (array->GetName() && input->GetArray(array->GetName()) == array))
    {
      continue;
    }
    for (vtkIdType i = 0; i < array->GetNumberOfValues(); ++i)
    {
      count += !std::isfinite(array->GetValue(i));
    }
  }
  return count;
}

struct RunResult
{
  Outcome outcome = Outcome::Computed;
  std::string message; ///< the first error or warning
};

/// Runs filter on input and checks the invariants; `result` is the array that success adds to output port 0.
inline RunResult runAndCheck(vtkAlgorithm* filter, vtkPolyData* input, const char* result, const std::string& label)
{
  MessageCatcher messages(filter);
  const Snapshot before(input);
  filter->SetInputDataObject(0, input);
  filter->Update();
  EXPECT_TRUE(Snapshot(input) == before) << label << ": the input changed";

  RunResult run;
  auto* output = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0));
  if (!messages.Errors.empty())
  {
    run.outcome = Outcome::Error;
    run.message = shortMessage(messages.Errors.front());
    EXPECT_EQ(output->GetNumberOfPoints(), 0) << label << ": an error left an output";
  }
  else if (!output->GetPointData()->GetArray(result))
  {
    run.outcome = Outcome::Empty;
    EXPECT_EQ(output->GetNumberOfPoints(), 0) << label;
    EXPECT_FALSE(messages.Warnings.empty()) << label << ": an empty output without a warning";
  }
  else
  {
    for (vtkFieldData* data :
      { static_cast<vtkFieldData*>(input->GetPointData()), static_cast<vtkFieldData*>(input->GetCellData()) })
    {
      vtkFieldData* out = data == input->GetPointData() ? static_cast<vtkFieldData*>(output->GetPointData())
                                                        : static_cast<vtkFieldData*>(output->GetCellData());
      for (int a = 0; a < data->GetNumberOfArrays(); ++a)
      {
        EXPECT_NE(out->GetArray(data->GetArray(a)->GetName()), nullptr)
          << label << ": input array " << data->GetArray(a)->GetName() << " not passed through";
      }
    }
    EXPECT_EQ(output->GetNumberOfPoints(), input->GetNumberOfPoints()) << label;
    EXPECT_EQ(output->GetNumberOfCells(), input->GetNumberOfCells()) << label;
    for (int port = 0; port < filter->GetNumberOfOutputPorts(); ++port)
    {
      auto* out = vtkPolyData::SafeDownCast(filter->GetOutputDataObject(port));
      EXPECT_EQ(newNonFinite(out->GetPointData(), input->GetPointData()), 0) << label << " port " << port;
      EXPECT_EQ(newNonFinite(out->GetFieldData(), input->GetFieldData()), 0) << label << " port " << port;
    }
  }
  if (run.message.empty())
  {
    run.message = shortMessage(!messages.Warnings.empty() ? messages.Warnings.front() : std::string());
  }
  for (const std::string& m : messages.Errors)
  {
    EXPECT_GT(shortMessage(m).size(), 30u) << label << ": a terse message: " << m;
  }
  return run;
}

} // namespace badinputs
