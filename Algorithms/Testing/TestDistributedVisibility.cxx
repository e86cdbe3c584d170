// The distributed best view's reductions (DistributedVisibility.h) over threads as processes, against the serial
// functions on the whole mesh: the camera model, the automatic up, the rank sum, the heaviest vertices and the seed
// views, the exact ray cast, coincident copies and the depth compositing.
#include "DistributedVisibility.h"
#include "RayVisibility.h"
#include "SeedViews.h"
#include "ViewSphere.h"

#include "SyntheticMeshes.h"
#include "ThreadProcesses.h"
#include "TrianglePieces.h"

#include <gtest/gtest.h>

#include <cmath>
#include <mutex>
#include <random>
#include <string>

namespace lps
{
namespace
{

/// A mesh that hides some of itself: an icosphere pushed in on one side, with bumps, so that rays get blocked.
test::Mesh dentedSphere()
{
  test::Mesh mesh = test::icosphere(3);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const Eigen::RowVector3d p = mesh.positions.row(v);
    const double dent = p[0] > 0.3 ? 0.8 * (p[0] - 0.3) : 0.0;
    mesh.positions.row(v) = p * (1.0 - dent + 0.05 * std::sin(7.0 * p[1]) * std::cos(5.0 * p[2]));
  }
  return mesh;
}

/// Per-vertex values with ties (a few distinct values per column), m columns.
std::vector<double> tiedValues(std::size_t n, int m)
{
  std::vector<double> values(n * static_cast<std::size_t>(m));
  std::mt19937 random(3);
  std::uniform_int_distribution<int> level(0, 9);
  for (double& x : values)
  {
    x = level(random) * 0.25;
  }
  return values;
}

class Problems
{
public:
  void add(int rank, const std::string& problem)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->List.push_back("process " + std::to_string(rank) + ": " + problem);
  }
  bool empty() const { return this->List.empty(); }
  std::string first() const { return this->List.empty() ? std::string() : this->List.front(); }
  std::size_t size() const { return this->List.size(); }

private:
  std::mutex Mutex;
  std::vector<std::string> List;
};

TEST(DistributedVisibility, ThePiecesSeeWhatTheWholeMeshSees)
{
  const test::Mesh mesh = dentedSphere();
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const int m = 4;
  const std::vector<double> values = tiedValues(n, m);
  // The serial run on the whole mesh.
  const CameraModel wholeModel = cameraModelOf(mesh.positions, 30.0, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d wholeUp = automaticUp(mesh.positions);
  const std::vector<double> wholeRanks = rankSum(values.data(), n, m);
  const RayVisibility wholeRays(mesh.positions, mesh.triangles);
  const std::vector<std::int32_t> wholeHeavy = heaviestVertices(wholeRanks, 40);
  const std::vector<Eigen::Vector3d> wholeSeeds = heavyVertexSeeds(wholeRays, wholeModel, wholeRanks, 40, 6);
  ASSERT_EQ(wholeSeeds.size(), 6u);
  const std::vector<Eigen::Vector3d> eyes = { wholeModel.position(Eigen::Vector3d::UnitX()),
    wholeModel.position(Eigen::Vector3d(-1, 2, 0.5).normalized()), wholeModel.position(-Eigen::Vector3d::UnitZ()) };
  std::vector<std::vector<unsigned char>> wholeVisible;
  for (const Eigen::Vector3d& eye : eyes)
  {
    wholeVisible.push_back(wholeRays.visibleFrom(eye));
    const auto seen = std::count(wholeVisible.back().begin(), wholeVisible.back().end(), 1);
    ASSERT_GT(seen, 0);
    ASSERT_LT(static_cast<std::size_t>(seen), n / 2 + n / 4); // some of it is hidden from every eye
  }

  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 21);
  Problems problems;
  test::ThreadProcesses processes(3);
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const int rank = group->rank();
    const test::TrianglePiece& piece = pieces[rank];
    DistributedSurface surface;
    surface.build(group, piece.positions, piece.triangles, &piece.ids);
    surface.finishHalo();
    const std::vector<std::int64_t>& ids = surface.globalIds();
    const std::size_t owned = surface.ownedCount();

    const CameraModel model = distributedCameraModel(surface, 30.0, Eigen::Vector3d::UnitY());
    if ((model.centre - wholeModel.centre).norm() > 1e-12 || std::abs(model.radius - wholeModel.radius) > 1e-12 ||
      (model.principalAxes.cwiseAbs() - wholeModel.principalAxes.cwiseAbs()).norm() > 1e-9)
    {
      problems.add(rank, "camera model");
    }
    if ((distributedAutomaticUp(surface) - wholeUp).norm() > 1e-12)
    {
      problems.add(rank, "automatic up");
    }

    std::vector<double> ownedValues(owned * m);
    for (std::size_t v = 0; v < owned; ++v)
    {
      std::copy_n(values.begin() + ids[v] * m, m, ownedValues.begin() + v * m);
    }
    const std::vector<double> ranks = distributedRankSum(*group, ownedValues.data(), owned, m);
    for (std::size_t v = 0; v < owned; ++v)
    {
      if (ranks[v] != wholeRanks[ids[v]])
      {
        problems.add(rank, "rank sum of vertex " + std::to_string(ids[v]));
      }
    }
    const std::vector<HeavyVertex> heavy = wholeMeshHeaviestVertices(surface, ranks, 40);
    if (heavy.size() != wholeHeavy.size())
    {
      problems.add(rank, "heavy vertex count");
    }
    for (std::size_t h = 0; h < std::min(heavy.size(), wholeHeavy.size()); ++h)
    {
      if (heavy[h].id != wholeHeavy[h] || heavy[h].position != mesh.positions.row(wholeHeavy[h]).transpose())
      {
        problems.add(rank, "heavy vertex " + std::to_string(h));
      }
    }

    // Ties everywhere: the smallest global ids, as the serial run takes the smallest indices.
    const std::vector<HeavyVertex> tied = wholeMeshHeaviestVertices(surface, std::vector<double>(owned, 1.0), 10);
    for (std::size_t h = 0; h < tied.size(); ++h)
    {
      if (tied[h].id != static_cast<std::int64_t>(h))
      {
        problems.add(rank, "tied heavy vertex " + std::to_string(h));
      }
    }
    if (tied.size() != 10)
    {
      problems.add(rank, "tied heavy vertex count");
    }

    const Points positions = surface.positions();
    const RayVisibility localRays(positions, surface.triangles());
    const std::vector<Eigen::Vector3d> seeds =
      distributedHeavyVertexSeeds(surface, localRays, wholeModel, ranks, 40, 6);
    if (seeds != wholeSeeds)
    {
      problems.add(rank, "seed views");
    }
    const DistributedRayCast rayCast(surface, localRays);
    for (std::size_t e = 0; e < eyes.size(); ++e)
    {
      std::vector<unsigned char> visible;
      rayCast.visibleFrom(eyes[e], visible, serialFor);
      for (std::size_t v = 0; v < owned; ++v)
      {
        if (visible[v] != wholeVisible[e][ids[v]])
        {
          problems.add(rank, "ray cast from eye " + std::to_string(e) + " at vertex " + std::to_string(ids[v]));
        }
      }
    }

    // Depth compositing: a pixel is lost where another process is nearer.
    const std::vector<float> depth = { static_cast<float>(rank), 2.0f - static_cast<float>(rank), 0.5f };
    const std::vector<unsigned char> lost = lostPixels(*group, depth);
    const std::vector<unsigned char> expected = { static_cast<unsigned char>(rank != 0),
      static_cast<unsigned char>(rank != 2), 0 };
    if (lost != expected)
    {
      problems.add(rank, "lost pixels");
    }
    if (sumViewScore(*group, rank + 1.0, false) != 6.0)
    {
      problems.add(rank, "view score sum");
    }
    try
    {
      sumViewScore(*group, 1.0, rank == 1);
      problems.add(rank, "a stop asked on one process did not stop this one");
    }
    catch (const Cancelled&)
    {
    }
  });
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.first();
}

TEST(DistributedVisibility, CoincidentCopiesOnTwoProcessesCountAsOne)
{
  // Two triangles that share a position but not a vertex id (a seam with GlobalIds that keep the copies apart).
  Points positions(6, 3);
  positions << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, -1, 0, 0, 0, -1, 0;
  test::ThreadProcesses processes(2);
  Problems problems;
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const int rank = group->rank();
    Points piece = positions.middleRows(3 * rank, 3);
    Triangles triangle(1, 3);
    triangle << 0, 1, 2;
    const std::vector<std::int64_t> ids = { 3 * rank, 3 * rank + 1, 3 * rank + 2 };
    DistributedSurface surface;
    surface.build(group, piece, triangle, &ids);
    surface.finishHalo();
    CoincidentCopies copies;
    copies.build(surface);
    std::vector<unsigned char> visible(surface.ownedCount(), 0);
    if (rank == 1)
    {
      for (std::size_t v = 0; v < surface.ownedCount(); ++v)
      {
        visible[v] = surface.globalIds()[v] == 3 ? 1 : 0; // the copy at the origin is seen here only
      }
    }
    copies.combine(visible);
    for (std::size_t v = 0; v < surface.ownedCount(); ++v)
    {
      const std::int64_t id = surface.globalIds()[v];
      const bool atOrigin = id == 0 || id == 3;
      if (static_cast<bool>(visible[v]) != atOrigin)
      {
        problems.add(rank, "vertex " + std::to_string(id));
      }
    }
  });
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.first();
}

} // namespace
} // namespace lps
