// DistributedSurface and the distributed segmentation over threads as processes (ThreadProcesses): the mesh cut
// into pieces of triangles as a partitioner cuts it (each piece numbers its own points; points on a cut are on
// several pieces), against the whole mesh.
#include "DistributedSegmentation.h"
#include "DistributedSurface.h"
#include "GatheredSurface.h"
#include "LabelSwopSegmentation.h"
#include "MeshTopology.h"
#include "SegmentFinishing.h"

#include "SyntheticMeshes.h"
#include "ThreadProcesses.h"
#include "TrianglePieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <mutex>
#include <random>
#include <set>

namespace lps
{
namespace
{

/// What each process saw, by global vertex: the ids it owns, its triangles (as global corner ids), its halo.
struct SurfaceView
{
  std::vector<std::int64_t> owned;
  std::set<std::array<std::int64_t, 3>> triangles;
  std::vector<std::int64_t> all;
  Points positions;
};

TEST(DistributedSurface, EveryVertexHasOneOwnerAndEveryProcessTheTrianglesAtItsVertices)
{
  const test::Mesh mesh = test::icosphere(3);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 5);
  for (const bool givenIds : { true, false })
  {
    test::ThreadProcesses processes(3);
    std::vector<SurfaceView> views(3);
    processes.run([&](const std::shared_ptr<const Communicator>& group) {
      const test::TrianglePiece& piece = pieces[group->rank()];
      DistributedSurface surface;
      surface.build(group, piece.positions, piece.triangles, givenIds ? &piece.ids : nullptr);
      SurfaceView& view = views[group->rank()];
      view.all = surface.globalIds();
      view.owned.assign(view.all.begin(), view.all.begin() + static_cast<std::ptrdiff_t>(surface.ownedCount()));
      view.positions = surface.positions();
      const Triangles triangles = surface.triangles();
      for (Eigen::Index t = 0; t < triangles.rows(); ++t)
      {
        view.triangles.insert(
          test::sortedCorners({ view.all[triangles(t, 0)], view.all[triangles(t, 1)], view.all[triangles(t, 2)] }));
      }
      EXPECT_EQ(static_cast<Eigen::Index>(view.triangles.size()), triangles.rows()) << "a triangle twice";
    });
    // Generated ids number the vertices in another order: map each id to the mesh vertex at its position.
    std::map<std::int64_t, std::int64_t> vertexOf;
    for (const SurfaceView& view : views)
    {
      for (std::size_t l = 0; l < view.all.size(); ++l)
      {
        std::int64_t match = -1;
        for (std::size_t v = 0; v < n; ++v)
        {
          if (mesh.positions.row(v) == view.positions.row(static_cast<Eigen::Index>(l)))
          {
            match = static_cast<std::int64_t>(v);
          }
        }
        ASSERT_GE(match, 0);
        const auto [it, inserted] = vertexOf.emplace(view.all[l], match);
        ASSERT_EQ(it->second, match) << "one id for two vertices";
        if (givenIds)
        {
          ASSERT_EQ(view.all[l], match) << "the given id is kept";
        }
      }
    }
    std::vector<int> owners(n, 0);
    for (int r = 0; r < 3; ++r)
    {
      for (const std::int64_t id : views[r].owned)
      {
        ++owners[vertexOf.at(id)];
      }
    }
    EXPECT_TRUE(std::all_of(owners.begin(), owners.end(), [](int c) { return c == 1; })) << "givenIds " << givenIds;
    for (int r = 0; r < 3; ++r)
    {
      std::set<std::int64_t> owned;
      for (const std::int64_t id : views[r].owned)
      {
        owned.insert(vertexOf.at(id));
      }
      std::set<std::array<std::int64_t, 3>> expected, got;
      for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
      {
        const std::array<std::int64_t, 3> corners = { mesh.triangles(t, 0), mesh.triangles(t, 1),
          mesh.triangles(t, 2) };
        if (owned.count(corners[0]) || owned.count(corners[1]) || owned.count(corners[2]))
        {
          expected.insert(test::sortedCorners(corners));
        }
      }
      for (const auto& corners : views[r].triangles)
      {
        got.insert(test::sortedCorners({ vertexOf.at(corners[0]), vertexOf.at(corners[1]), vertexOf.at(corners[2]) }));
      }
      EXPECT_EQ(got, expected) << "process " << r << ", givenIds " << givenIds;
    }
  }
}

TEST(DistributedSurface, GlobalMeasuresCountEveryDistinctEdgeAndTriangleOnce)
{
  const test::Mesh mesh = test::icosphere(3);
  std::set<std::pair<std::int32_t, std::int32_t>> edges;
  double area = 0.0;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::int32_t a = mesh.triangles(t, k), b = mesh.triangles(t, (k + 1) % 3);
      edges.insert({ std::min(a, b), std::max(a, b) });
    }
    const Eigen::Vector3d p0 = mesh.positions.row(mesh.triangles(t, 0)), p1 = mesh.positions.row(mesh.triangles(t, 1)),
                          p2 = mesh.positions.row(mesh.triangles(t, 2));
    area += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  double lengthSum = 0.0;
  for (const auto& [a, b] : edges)
  {
    lengthSum += (mesh.positions.row(a) - mesh.positions.row(b)).norm();
  }
  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 7);
  test::ThreadProcesses processes(3);
  std::vector<OwnedMeasures> seen(3);
  std::vector<double> means(3);
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const test::TrianglePiece& piece = pieces[group->rank()];
    DistributedSurface surface;
    surface.build(group, piece.positions, piece.triangles, &piece.ids);
    seen[group->rank()] = surface.globalMeasures();
    means[group->rank()] = surface.meanEdgeLength();
  });
  for (int r = 0; r < 3; ++r)
  {
    EXPECT_EQ(seen[r].edgeCount, static_cast<std::int64_t>(edges.size())) << "process " << r;
    EXPECT_NEAR(seen[r].edgeLengthSum, lengthSum, 1e-12 * lengthSum) << "process " << r;
    EXPECT_NEAR(seen[r].area, area, 1e-12 * area) << "process " << r;
    EXPECT_NEAR(means[r], lengthSum / static_cast<double>(edges.size()), 1e-12) << "process " << r;
  }
}

TEST(DistributedSurface, TheHaloHoldsTheBallAndTheRingsAndTheExchangeFillsItFromTheOwners)
{
  const test::Mesh mesh = test::icosphere(3);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 9);
  const double radius = 0.3;
  const double wholeMeanEdge =
    meanEdgeLength(mesh.positions, mesh.triangles, buildMeshTopology(static_cast<std::size_t>(n), mesh.triangles));
  const auto valueOf = [&](std::int64_t v, int component) {
    return std::sin(3.0 * mesh.positions(v, 0) + component) + mesh.positions(v, 2);
  };
  std::mutex failures;
  std::vector<std::string> problems;
  test::ThreadProcesses processes(3);
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const test::TrianglePiece& piece = pieces[group->rank()];
    DistributedSurface surface;
    surface.build(group, piece.positions, piece.triangles, &piece.ids);
    surface.addSpatialHalo(radius);
    surface.growRings(1);
    surface.finishHalo();
    const std::vector<std::int64_t>& ids = surface.globalIds();
    const std::size_t owned = surface.ownedCount();
    const std::set<std::int64_t> held(ids.begin(), ids.end());
    const auto report = [&](const std::string& problem) {
      std::lock_guard<std::mutex> lock(failures);
      problems.push_back("process " + std::to_string(group->rank()) + ": " + problem);
    };
    // Every vertex within the radius of an owned vertex is held.
    for (std::size_t o = 0; o < owned; ++o)
    {
      for (std::size_t v = 0; v < n; ++v)
      {
        if ((mesh.positions.row(v) - mesh.positions.row(ids[o])).norm() < radius && !held.count(v))
        {
          report("vertex " + std::to_string(v) + " in the ball of " + std::to_string(ids[o]) + " missing");
        }
      }
    }
    // growRings(1): the triangles at every vertex one hop from an owned one.
    const Triangles triangles = surface.triangles();
    std::set<std::array<std::int64_t, 3>> local;
    for (Eigen::Index t = 0; t < triangles.rows(); ++t)
    {
      local.insert(test::sortedCorners({ ids[triangles(t, 0)], ids[triangles(t, 1)], ids[triangles(t, 2)] }));
    }
    std::set<std::int64_t> oneHop(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(owned));
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    {
      for (int c = 0; c < 3; ++c)
      {
        if (std::find(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(owned), mesh.triangles(t, c)) !=
          ids.begin() + static_cast<std::ptrdiff_t>(owned))
        {
          for (int d = 0; d < 3; ++d)
          {
            oneHop.insert(mesh.triangles(t, d));
          }
        }
      }
    }
    for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
    {
      const std::array<std::int64_t, 3> corners = { mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) };
      if ((oneHop.count(corners[0]) || oneHop.count(corners[1]) || oneHop.count(corners[2])) &&
        !local.count(test::sortedCorners(corners)))
      {
        report("triangle " + std::to_string(t) + " at a vertex one hop away missing");
      }
    }
    // The exchange: owned rows in, halo rows from their owners.
    const int components = 2;
    std::vector<double> rows(ids.size() * components, -1.0);
    for (std::size_t l = 0; l < owned; ++l)
    {
      for (int c = 0; c < components; ++c)
      {
        rows[l * components + c] = valueOf(ids[l], c);
      }
    }
    surface.exchange(rows.data(), components);
    for (std::size_t l = 0; l < ids.size(); ++l)
    {
      for (int c = 0; c < components; ++c)
      {
        if (rows[l * components + c] != valueOf(ids[l], c))
        {
          report("exchanged row of vertex " + std::to_string(ids[l]) + " wrong");
        }
      }
    }
    // toLocalRows: the piece's points in, the local rows out (owned copied, halo exchanged).
    std::vector<double> pieceValues(piece.ids.size());
    for (std::size_t k = 0; k < piece.ids.size(); ++k)
    {
      pieceValues[k] = valueOf(piece.ids[k], 1);
    }
    std::vector<double> localRows(ids.size(), -1.0);
    surface.toLocalRows(pieceValues.data(), 1, localRows.data());
    for (std::size_t l = 0; l < ids.size(); ++l)
    {
      if (localRows[l] != valueOf(ids[l], 1))
      {
        report("local row of vertex " + std::to_string(ids[l]) + " wrong");
      }
    }
    if (std::abs(surface.meanEdgeLength() - wholeMeanEdge) > 1e-12 * wholeMeanEdge)
    {
      report("mean edge length");
    }
    // completePiece: the piece's own point rows, filled where this process owns the point, completed elsewhere.
    std::vector<double> pieceRows(piece.ids.size(), -1.0);
    const std::vector<std::int64_t>& rowOf = surface.ownedPieceRows();
    for (std::size_t l = 0; l < owned; ++l)
    {
      pieceRows[rowOf[l]] = valueOf(ids[l], 0);
    }
    surface.completePiece(pieceRows.data(), 1);
    for (std::size_t k = 0; k < piece.ids.size(); ++k)
    {
      if (pieceRows[k] != valueOf(piece.ids[k], 0))
      {
        report("completed row of point " + std::to_string(piece.ids[k]) + " wrong");
      }
    }
  });
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.front();
}

TEST(GatheredSurface, ProcessZeroHoldsTheWholeMeshAndTheRowsGoThereAndBack)
{
  const test::Mesh mesh = test::icosphere(2);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 17);
  std::set<std::array<std::int64_t, 3>> wholeTriangles;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    wholeTriangles.insert(test::sortedCorners({ mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) }));
  }
  std::mutex failures;
  std::vector<std::string> problems;
  test::ThreadProcesses processes(3);
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const test::TrianglePiece& piece = pieces[group->rank()];
    const auto report = [&](const std::string& problem) {
      std::lock_guard<std::mutex> lock(failures);
      problems.push_back("process " + std::to_string(group->rank()) + ": " + problem);
    };
    DistributedSurface surface;
    surface.build(group, piece.positions, piece.triangles, &piece.ids);
    GatheredSurface whole;
    whole.gather(std::move(surface));
    // With ids 0..n−1, vertex i of the gathered mesh is mesh vertex i.
    if (group->rank() == 0)
    {
      if (whole.positions() != mesh.positions)
      {
        report("gathered positions");
      }
      std::set<std::array<std::int64_t, 3>> gathered;
      for (Eigen::Index t = 0; t < whole.triangles().rows(); ++t)
      {
        gathered.insert(
          test::sortedCorners({ whole.triangles()(t, 0), whole.triangles()(t, 1), whole.triangles()(t, 2) }));
      }
      if (gathered != wholeTriangles || whole.triangles().rows() != mesh.triangles.rows())
      {
        report("gathered triangles");
      }
    }
    else if (whole.positions().rows() != 0)
    {
      report("a mesh away from process 0");
    }
    // A piece array with this process's owned rows filled goes to process 0 in whole-mesh order.
    std::vector<double> pieceRows(piece.ids.size() * 2, -1.0);
    const std::vector<std::int64_t>& rowOf = whole.surface().ownedPieceRows();
    for (std::size_t v = 0; v < rowOf.size(); ++v)
    {
      const std::int64_t id = whole.surface().globalIds()[v];
      pieceRows[2 * rowOf[v]] = static_cast<double>(id);
      pieceRows[2 * rowOf[v] + 1] = -static_cast<double>(id);
    }
    const std::vector<double> rows = whole.gatherPiece(pieceRows.data(), 2);
    if (group->rank() == 0)
    {
      for (std::size_t v = 0; v < n; ++v)
      {
        if (rows[2 * v] != static_cast<double>(v) || rows[2 * v + 1] != -static_cast<double>(v))
        {
          report("gathered row " + std::to_string(v));
        }
      }
    }
    // And back: every point of every piece gets its row, a second copy included.
    std::vector<double> wholeRows(group->rank() == 0 ? n : 0);
    for (std::size_t v = 0; v < wholeRows.size(); ++v)
    {
      wholeRows[v] = 0.5 * static_cast<double>(v);
    }
    std::vector<double> back(piece.ids.size(), -1.0);
    whole.scatterToPiece(wholeRows, 1, back.data());
    for (std::size_t k = 0; k < back.size(); ++k)
    {
      if (back[k] != 0.5 * static_cast<double>(piece.ids[k]))
      {
        report("scattered row of point " + std::to_string(piece.ids[k]));
      }
    }
    if (whole.fromRoot(group->rank() == 0 ? std::vector<double>{ 4.0, 2.0 } : std::vector<double>{}) !=
      std::vector<double>({ 4.0, 2.0 }))
    {
      report("fromRoot");
    }
  });
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.front();
}

TEST(DistributedSegmentation, TrianglePiecesGiveTheSerialLabelsAfterMergeSmoothingAndIslands)
{
  const test::Mesh mesh = test::icosphere(3);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<double> level(n);
  std::mt19937 random(11);
  std::uniform_real_distribution<double> noise(0.0, 0.05);
  for (std::size_t v = 0; v < n; ++v) // bumps of several sizes; the noise breaks the icosphere's symmetries
  {
    const Eigen::RowVector3d p = mesh.positions.row(v);
    level[v] = std::sin(5.0 * p[0]) * std::cos(3.0 * p[1]) + 0.5 * std::sin(7.0 * p[2] + 1.0) + noise(random);
  }
  SegmentationOptions options;
  options.numberOfSegments = 5;
  options.numberOfRings = 3;
  options.sigma = 0.2;
  SegmentFinishing finishing;
  finishing.reach = 0.16;
  finishing.wanted = options.numberOfSegments;

  // The serial filter's steps: the segmentation, face labels by majority, the finishing.
  const SegmentationResult serial = labelSwopSegmentation(mesh.positions, mesh.triangles, level, options);
  ASSERT_GT(serial.exemplars, options.numberOfSegments);
  std::vector<std::int64_t> offsets{ 0 }, corners;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    corners.insert(corners.end(), { mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) });
    offsets.push_back(static_cast<std::int64_t>(corners.size()));
  }
  std::vector<std::int32_t> serialFaces = majorityFaceLabels(offsets, corners, serial.vertexLabel);
  std::vector<std::int32_t> serialVertices = serial.vertexLabel;
  finishSegmentLabels(finishing, offsets, corners, mesh.positions, serialFaces, serialVertices);
  std::map<std::array<std::int64_t, 3>, std::int32_t> serialFaceOf;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    serialFaceOf[test::sortedCorners({ mesh.triangles(t, 0), mesh.triangles(t, 1), mesh.triangles(t, 2) })] =
      serialFaces[t];
  }

  const std::vector<test::TrianglePiece> pieces = test::cutByTriangles(mesh, 3, 13);
  std::mutex failures;
  std::vector<std::string> problems;
  test::ThreadProcesses processes(3);
  processes.run([&](const std::shared_ptr<const Communicator>& group) {
    const test::TrianglePiece& piece = pieces[group->rank()];
    const auto report = [&](const std::string& problem) {
      std::lock_guard<std::mutex> lock(failures);
      problems.push_back("process " + std::to_string(group->rank()) + ": " + problem);
    };
    DistributedSurface surface;
    surface.build(group, piece.positions, piece.triangles, &piece.ids);
    surface.growRings(options.numberOfRings - 1);
    surface.finishHalo();
    const std::vector<std::int64_t>& ids = surface.globalIds();
    std::vector<double> localLevel(ids.size());
    for (std::size_t l = 0; l < surface.ownedCount(); ++l)
    {
      localLevel[l] = level[ids[l]];
    }
    surface.exchange(localLevel.data(), 1);
    const PieceSegmentation part = segmentPiece(
      surface.positions(), surface.triangles(), localLevel, ids, surface.ownedCount(), options,
      [&surface](double* rows, int components) { surface.exchange(rows, components); },
      [&group](bool mine) { return group->all(mine); });
    int segments = 0;
    const std::vector<std::int32_t> owned = mergeDistributedSegments(*group, part, options, segments);
    if (segments != serial.segments)
    {
      report("segments " + std::to_string(segments));
    }
    for (std::size_t l = 0; l < owned.size(); ++l)
    {
      if (owned[l] != serial.vertexLabel[ids[l]])
      {
        report("merged label of vertex " + std::to_string(ids[l]));
      }
    }
    // The piece's points: their owners' labels; its triangles: the majority; then the finishing on process 0.
    std::vector<double> pieceLabels(piece.ids.size());
    for (std::size_t l = 0; l < owned.size(); ++l)
    {
      pieceLabels[surface.ownedPieceRows()[l]] = owned[l];
    }
    surface.completePiece(pieceLabels.data(), 1);
    std::vector<std::int32_t> vertexLabel(pieceLabels.begin(), pieceLabels.end());
    std::vector<std::int64_t> pieceOffsets{ 0 }, pieceCorners;
    for (Eigen::Index t = 0; t < piece.triangles.rows(); ++t)
    {
      pieceCorners.insert(pieceCorners.end(), { piece.triangles(t, 0), piece.triangles(t, 1), piece.triangles(t, 2) });
      pieceOffsets.push_back(static_cast<std::int64_t>(pieceCorners.size()));
    }
    const std::vector<std::int32_t> faceLabel = majorityFaceLabels(pieceOffsets, pieceCorners, vertexLabel);
    int filled = -1;
    const std::vector<std::int32_t> finished = finishDistributedSegments(
      *group, finishing, piece.ids, piece.positions, pieceOffsets, pieceCorners, faceLabel, vertexLabel, filled);
    for (Eigen::Index t = 0; t < piece.triangles.rows(); ++t)
    {
      const auto key = test::sortedCorners(
        { piece.ids[piece.triangles(t, 0)], piece.ids[piece.triangles(t, 1)], piece.ids[piece.triangles(t, 2)] });
      if (finished[t] != serialFaceOf.at(key))
      {
        report("finished label of a triangle at vertex " + std::to_string(key[0]));
      }
    }
    for (std::size_t k = 0; k < piece.ids.size(); ++k)
    {
      if (vertexLabel[k] != serialVertices[piece.ids[k]])
      {
        report("finished label of vertex " + std::to_string(piece.ids[k]));
      }
    }
    if (filled != 0)
    {
      report("filled " + std::to_string(filled));
    }
  });
  EXPECT_TRUE(problems.empty()) << problems.size() << " problems, the first: " << problems.front();
  // The smoothing moved something, so the finishing on process 0 is tested, not only the merge.
  EXPECT_NE(serialFaces, majorityFaceLabels(offsets, corners, serial.vertexLabel));
}

} // namespace
} // namespace lps
