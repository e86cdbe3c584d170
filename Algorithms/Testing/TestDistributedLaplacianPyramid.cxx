// The distributed 3DLPS and Context against the serial ones: a mesh cut into pieces, one thread per piece, the
// halo exchange done through shared memory between barriers (what vtkMultiProcessController does across ranks).
#include "ContextSignature.h"
#include "DistributedLaplacianPyramid.h"
#include "DistributedSegmentation.h"
#include "GaussianOperator.h"

#include "SyntheticMeshes.h"
#include "ThreadProcesses.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <mutex>
#include <queue>
#include <random>
#include <thread>

namespace lps
{
namespace
{

/// One process's piece: local vertex l is global vertex ids[l]; the first `owned` are its own.
struct Piece
{
  std::vector<std::int64_t> ids;
  std::size_t owned = 0;
  Points positions;
  Triangles triangles;
};

/// What vtkMultiProcessController does across ranks, for threads: owned rows are published by global id between
/// two barriers and the halo rows read back; `all` is a collective AND.
class SharedMemoryProcesses
{
public:
  SharedMemoryProcesses(int count, std::size_t vertices)
    : Sync(count)
    , Vertices(vertices)
  {
  }

  HaloExchange exchangeFor(const Piece& piece)
  {
    return [this, &piece](double* rows, int components) {
      this->Sync.wait();
      {
        std::lock_guard<std::mutex> lock(this->Mutex);
        this->Table.resize(this->Vertices * components);
        for (std::size_t l = 0; l < piece.owned; ++l)
        {
          std::copy_n(rows + l * components, components, this->Table.data() + piece.ids[l] * components);
        }
      }
      this->Sync.wait();
      for (std::size_t l = piece.owned; l < piece.ids.size(); ++l)
      {
        std::copy_n(this->Table.data() + piece.ids[l] * components, components, rows + l * components);
      }
    };
  }

  bool all(bool mine)
  {
    this->Sync.wait();
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Verdict = this->Verdict && mine;
    }
    this->Sync.wait();
    const bool result = this->Verdict;
    this->Sync.wait();
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Verdict = true; // every thread has read it: reset for the next vote
    }
    this->Sync.wait();
    return result;
  }

private:
  test::Barrier Sync;
  std::size_t Vertices;
  std::mutex Mutex;
  std::vector<double> Table;
  bool Verdict = true;
};

/// Piece r of a mesh whose vertex v belongs to owner[v]: the owned vertices (in reverse global order, so that
/// local and global numbering differ), then every other corner of their triangles and every vertex within radius.
Piece makePiece(const test::Mesh& mesh, const std::vector<int>& owner, int r, double radius)
{
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  Piece piece;
  std::vector<std::int64_t> local(n, -1);
  for (std::size_t v = n; v-- > 0;)
  {
    if (owner[v] == r)
    {
      local[v] = static_cast<std::int64_t>(piece.ids.size());
      piece.ids.push_back(static_cast<std::int64_t>(v));
    }
  }
  piece.owned = piece.ids.size();
  const auto add = [&](std::size_t v) {
    if (local[v] < 0)
    {
      local[v] = static_cast<std::int64_t>(piece.ids.size());
      piece.ids.push_back(static_cast<std::int64_t>(v));
    }
  };
  std::vector<Eigen::Index> kept;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    const auto tri = mesh.triangles.row(t);
    if (owner[tri[0]] == r || owner[tri[1]] == r || owner[tri[2]] == r)
    {
      kept.push_back(t);
      for (int c = 0; c < 3; ++c)
      {
        add(static_cast<std::size_t>(tri[c]));
      }
    }
  }
  for (std::size_t o = 0; o < piece.owned; ++o)
  {
    for (std::size_t v = 0; v < n; ++v)
    {
      if ((mesh.positions.row(v) - mesh.positions.row(piece.ids[o])).norm() < radius)
      {
        add(v);
      }
    }
  }
  piece.positions.resize(static_cast<Eigen::Index>(piece.ids.size()), 3);
  for (std::size_t l = 0; l < piece.ids.size(); ++l)
  {
    piece.positions.row(static_cast<Eigen::Index>(l)) = mesh.positions.row(piece.ids[l]);
  }
  piece.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      piece.triangles(static_cast<Eigen::Index>(k), c) = static_cast<std::int32_t>(local[mesh.triangles(kept[k], c)]);
    }
  }
  return piece;
}

/// Pieces by the angle around the z axis.
std::vector<int> ownersByAngle(const test::Mesh& mesh, int pieces)
{
  std::vector<int> owner(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < owner.size(); ++v)
  {
    const double angle = std::atan2(mesh.positions(v, 1), mesh.positions(v, 0)) + M_PI; // [0, 2π]
    owner[v] = std::min(pieces - 1, static_cast<int>(angle / (2.0 * M_PI) * pieces));
  }
  return owner;
}

struct DistributedRun
{
  std::vector<double> signature; // n×m in global order
  double sigma = 0.0;
};

/// Runs the pieces concurrently; HaloExchange publishes owned rows to a global table and reads the halo back.
DistributedRun runDistributed(const test::Mesh& mesh, const std::vector<Piece>& pieces, const SignatureOptions& options)
{
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const int m = options.numberOfLevels;
  const int count = static_cast<int>(pieces.size());
  OwnedMeasures global;
  for (const Piece& piece : pieces)
  {
    const OwnedMeasures own = ownedMeasures(piece.positions, piece.triangles, piece.ids, piece.owned);
    global.edgeLengthSum += own.edgeLengthSum;
    global.edgeCount += own.edgeCount;
    global.area += own.area;
  }
  DistributedRun run;
  run.signature.assign(n * m, std::nan(""));
  SharedMemoryProcesses processes(count, n);
  std::vector<std::thread> threads;
  std::vector<double> sigmas(pieces.size());
  for (int r = 0; r < count; ++r)
  {
    threads.emplace_back([&, r] {
      const Piece& piece = pieces[r];
      const HaloExchange exchange = processes.exchangeFor(piece);
      std::vector<double> own(piece.owned * m);
      const SignatureResult result = computeDistributedLaplacianPyramidSignature(piece.positions, piece.triangles,
        piece.owned, global, options, exchange, SignatureOutput{ own.data(), nullptr });
      sigmas[r] = result.sigma;
      for (std::size_t l = 0; l < piece.owned; ++l)
      {
        std::copy_n(own.data() + l * m, m, run.signature.data() + piece.ids[l] * m);
      }
    });
  }
  for (std::thread& thread : threads)
  {
    thread.join();
  }
  run.sigma = sigmas[0];
  return run;
}

double maxRelativeDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), 1e-300));
  }
  return worst;
}

/// Piece r for the ring-based steps: the owned vertices, then every vertex within nr hops; the triangles at the
/// vertices fewer than nr hops away (what DistributedSurface::growRings(nr − 1) gathers).
Piece makeRingPiece(const test::Mesh& mesh, const std::vector<int>& owner, int r, int nr)
{
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const SparseRows rings = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  Piece piece;
  std::vector<int> hops(n, -1);
  std::queue<std::size_t> queue;
  for (std::size_t v = n; v-- > 0;)
  {
    if (owner[v] == r)
    {
      hops[v] = 0;
      queue.push(v);
      piece.ids.push_back(static_cast<std::int64_t>(v));
    }
  }
  piece.owned = piece.ids.size();
  while (!queue.empty())
  {
    const std::size_t v = queue.front();
    queue.pop();
    for (std::int64_t e = rings.rowStart[v]; e < rings.rowStart[v + 1]; ++e)
    {
      const std::size_t w = static_cast<std::size_t>(rings.column[e]);
      if (hops[w] < 0 && hops[v] < nr)
      {
        hops[w] = hops[v] + 1;
        queue.push(w);
        piece.ids.push_back(static_cast<std::int64_t>(w));
      }
    }
  }
  std::vector<std::int32_t> local(n, -1);
  for (std::size_t l = 0; l < piece.ids.size(); ++l)
  {
    local[piece.ids[l]] = static_cast<std::int32_t>(l);
  }
  std::vector<std::array<std::int32_t, 3>> kept;
  for (Eigen::Index t = 0; t < mesh.triangles.rows(); ++t)
  {
    const auto tri = mesh.triangles.row(t);
    if (std::any_of(
          tri.data(), tri.data() + 3, [&](std::int32_t v) { return hops[v] >= 0 && hops[v] < std::max(nr, 1); }))
    {
      kept.push_back({ local[tri[0]], local[tri[1]], local[tri[2]] });
    }
  }
  piece.triangles.resize(static_cast<Eigen::Index>(kept.size()), 3);
  for (std::size_t k = 0; k < kept.size(); ++k)
  {
    for (int c = 0; c < 3; ++c)
    {
      piece.triangles(static_cast<Eigen::Index>(k), c) = kept[k][c];
    }
  }
  piece.positions.resize(static_cast<Eigen::Index>(piece.ids.size()), 3);
  for (std::size_t l = 0; l < piece.ids.size(); ++l)
  {
    piece.positions.row(static_cast<Eigen::Index>(l)) = mesh.positions.row(piece.ids[l]);
  }
  return piece;
}

TEST(DistributedLaplacianPyramid, ThreePiecesMatchTheSerialSignature)
{
  const test::Mesh mesh = test::icosphere(3);
  SignatureOptions options;
  options.numberOfLevels = 12;
  options.sigmaFactor = 1.5; // a ball of several rings, so the 3σ halo reaches past the 1-ring
  const SignatureResult serial = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
  const std::vector<int> owner = ownersByAngle(mesh, 3);
  std::vector<Piece> pieces;
  for (int r = 0; r < 3; ++r)
  {
    pieces.push_back(makePiece(mesh, owner, r, 3.0 * serial.sigma));
    ASSERT_GT(pieces.back().ids.size(), pieces.back().owned + 20); // a real halo
  }
  const DistributedRun run = runDistributed(mesh, pieces, options);
  EXPECT_NEAR(run.sigma, serial.sigma, 1e-14 * serial.sigma);
  EXPECT_LT(maxRelativeDifference(run.signature, serial.signature), 1e-12);
}

TEST(DistributedLaplacianPyramid, AHaloTooSmallGivesAnotherSignature)
{
  // The check above could not fail if the halo did not matter: with only the 1-ring corners, G is truncated.
  const test::Mesh mesh = test::icosphere(3);
  SignatureOptions options;
  options.numberOfLevels = 12;
  options.sigmaFactor = 1.5;
  const SignatureResult serial = computeLaplacianPyramidSignature(mesh.positions, mesh.triangles, options);
  const std::vector<int> owner = ownersByAngle(mesh, 3);
  std::vector<Piece> pieces;
  for (int r = 0; r < 3; ++r)
  {
    pieces.push_back(makePiece(mesh, owner, r, 0.0));
  }
  const DistributedRun run = runDistributed(mesh, pieces, options);
  EXPECT_GT(maxRelativeDifference(run.signature, serial.signature), 1e-6);
}

TEST(DistributedLaplacianPyramid, OwnedMeasuresSumToTheSerialMeanEdgeAndArea)
{
  const test::Mesh mesh = test::planarGrid(12, 0.2);
  std::vector<int> owner(static_cast<std::size_t>(mesh.positions.rows()));
  for (std::size_t v = 0; v < owner.size(); ++v)
  {
    owner[v] = std::min(3, static_cast<int>(mesh.positions(v, 0) / 3.0)); // four bands along x
  }
  OwnedMeasures sum;
  for (int r = 0; r < 4; ++r)
  {
    const Piece piece = makePiece(mesh, owner, r, 0.0);
    const OwnedMeasures own = ownedMeasures(piece.positions, piece.triangles, piece.ids, piece.owned);
    sum.edgeLengthSum += own.edgeLengthSum;
    sum.edgeCount += own.edgeCount;
    sum.area += own.area;
  }
  const MeshTopology topology = buildMeshTopology(static_cast<std::size_t>(mesh.positions.rows()), mesh.triangles);
  EXPECT_EQ(sum.edgeCount, 12 * 13 * 2 + 12 * 12); // rows, columns and one diagonal per cell
  EXPECT_NEAR(sum.edgeLengthSum / sum.edgeCount, meanEdgeLength(mesh.positions, mesh.triangles, topology), 1e-14);
  EXPECT_NEAR(sum.area, surfaceArea(mesh.positions, mesh.triangles), 1e-12);
}

TEST(DistributedLaplacianPyramid, RefusesMovingGaussianNeighbourhoods)
{
  const test::Mesh mesh = test::icosphere(1);
  SignatureOptions options;
  options.gaussianWeights = GaussianWeights::Updated;
  const std::vector<std::int64_t> ids(static_cast<std::size_t>(mesh.positions.rows()));
  OwnedMeasures global{ 1.0, 1, 1.0 };
  std::vector<double> out(ids.size() * 30);
  EXPECT_THROW(computeDistributedLaplacianPyramidSignature(
                 mesh.positions, mesh.triangles, ids.size(), global, options, [](double*, int) {},
                 SignatureOutput{ out.data(), nullptr }),
    std::invalid_argument);
}

TEST(DistributedContext, OwnedRowsOfAPieceWithTheirRingsMatchTheWholeMesh)
{
  const test::Mesh mesh = test::icosphere(3);
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  const int m = 3, nr = 4;
  std::vector<double> signature(n * m);
  for (std::size_t i = 0; i < signature.size(); ++i)
  {
    signature[i] = std::sin(0.37 * static_cast<double>(i)) + 1.5;
  }
  const SparseRows rings = buildOneRings(mesh.triangles, buildMeshTopology(n, mesh.triangles));
  std::vector<double> whole(n * m * (nr + 1));
  contextSignature(rings, &mesh.positions, signature.data(), m, nr, whole.data());

  // Piece 0: the vertices with x > 0.3, then every vertex within nr hops, with the triangles at those < nr away.
  std::vector<int> owner(n);
  for (std::size_t v = 0; v < n; ++v)
  {
    owner[v] = mesh.positions(v, 0) > 0.3 ? 0 : 1;
  }
  const Piece piece = makeRingPiece(mesh, owner, 0, nr);
  const std::vector<std::int64_t>& ids = piece.ids;
  const std::size_t owned = piece.owned;
  const Triangles& triangles = piece.triangles;
  const Points& positions = piece.positions;
  std::vector<double> pieceSignature(ids.size() * m);
  for (std::size_t l = 0; l < ids.size(); ++l)
  {
    std::copy_n(signature.data() + ids[l] * m, m, pieceSignature.data() + l * m);
  }
  ASSERT_LT(ids.size(), n); // a real cut
  const SparseRows pieceRings = buildOneRings(triangles, buildMeshTopology(ids.size(), triangles));
  std::vector<double> context(owned * m * (nr + 1));
  contextSignature(pieceRings, &positions, pieceSignature.data(), m, nr, context.data(), serialFor, {}, owned);
  const std::size_t width = static_cast<std::size_t>(m) * (nr + 1);
  for (std::size_t l = 0; l < owned; ++l)
  {
    for (std::size_t k = 0; k < width; ++k)
    {
      ASSERT_NEAR(context[l * width + k], whole[ids[l] * width + k], 1e-12) << "vertex " << ids[l] << " value " << k;
    }
  }
}

TEST(DistributedSegmentation, ThreePiecesGiveTheSerialSegmentation)
{
  // A bumpy sphere, so that the merge's crease terms see concave edges.
  test::Mesh mesh = test::icosphere(3);
  for (Eigen::Index v = 0; v < mesh.positions.rows(); ++v)
  {
    const Eigen::RowVector3d p = mesh.positions.row(v);
    mesh.positions.row(v) *= 1.0 + 0.08 * std::sin(4.0 * p[0] + 1.0) * std::cos(5.0 * p[1]) * std::sin(3.0 * p[2]);
  }
  const std::size_t n = static_cast<std::size_t>(mesh.positions.rows());
  std::vector<double> level(n);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> noise(0.0, 0.05);
  for (std::size_t v = 0; v < n; ++v) // bumps of several sizes, so the climb finds many exemplars to merge
  {
    const Eigen::RowVector3d p = mesh.positions.row(v);
    // The noise breaks the icosphere's symmetries: with exact ties in D, the tie-break would see rounding.
    level[v] = std::sin(5.0 * p[0]) * std::cos(3.0 * p[1]) + 0.5 * std::sin(7.0 * p[2] + 1.0) + noise(random);
  }
  const std::vector<int> owner = ownersByAngle(mesh, 3);
  // Two regions (caps around +z and +x, as limbs would be) for the runs with regions.
  std::vector<std::int32_t> capRegions(n, -1);
  for (std::size_t v = 0; v < n; ++v)
  {
    const Eigen::RowVector3d p = mesh.positions.row(static_cast<Eigen::Index>(v));
    capRegions[v] = p[2] > 0.6 ? 0 : p[0] > 0.7 ? 1 : -1;
  }
  const SegmentationOperators operators = buildSegmentationOperators(n, mesh.triangles);
  for (const bool withRegions : { false, true })
  {
    const std::vector<std::int32_t> regions = withRegions ? capRegions : std::vector<std::int32_t>();
    for (const MergeCriterion merge : { MergeCriterion::SignatureWard, MergeCriterion::BoundaryDensity })
    {
      for (const ExemplarMode mode : { ExemplarMode::Minima, ExemplarMode::Maxima })
      {
        SegmentationOptions options;
        options.numberOfSegments = 4;
        options.numberOfRings = 2;
        options.sigma = 0.2;
        options.merge = merge;
        options.mode = mode;
        options.creaseWeight = withRegions ? 6.0 : 0.0; // the crease terms, as the filter's defaults have them
        options.creaseFactor = withRegions ? 0.1 : 0.0;
        const SegmentationResult serial =
          labelSwopSegmentation(mesh.positions, mesh.triangles, level, options, operators, serialFor, regions);
        ASSERT_GT(serial.exemplars, 8);

        std::vector<Piece> pieces;
        for (int r = 0; r < 3; ++r)
        {
          pieces.push_back(makeRingPiece(mesh, owner, r, options.numberOfRings));
        }
        SharedMemoryProcesses processes(3, n);
        std::vector<PieceSegmentation> parts(3);
        std::vector<std::thread> threads;
        for (int r = 0; r < 3; ++r)
        {
          threads.emplace_back([&, r] {
            const Piece& piece = pieces[r];
            const HaloExchange exchange = processes.exchangeFor(piece);
            const AllProcesses all = [&processes](bool mine) { return processes.all(mine); };
            std::vector<double> pieceLevel(piece.ids.size());
            std::vector<std::int32_t> pieceRegion(regions.empty() ? 0 : piece.ids.size());
            for (std::size_t l = 0; l < piece.ids.size(); ++l)
            {
              pieceLevel[l] = level[piece.ids[l]];
              if (!regions.empty())
              {
                pieceRegion[l] = regions[piece.ids[l]];
              }
            }
            parts[r] = segmentPiece(piece.positions, piece.triangles, pieceLevel, piece.ids, piece.owned, options,
              exchange, all, serialFor, pieceRegion);
          });
        }
        for (std::thread& thread : threads)
        {
          thread.join();
        }
        std::vector<std::int64_t> keys;
        const SegmentGraph graph = combineSegmentGraphs(parts, keys);
        if (withRegions)
        {
          EXPECT_GT(static_cast<int>(keys.size()), serial.exemplars); // basins split by the regions
          EXPECT_EQ(graph.region.size(), keys.size());
        }
        else
        {
          EXPECT_EQ(static_cast<int>(keys.size()), serial.exemplars);
        }
        int segments = 0;
        const std::vector<std::int32_t> final = mergeSegments(graph, options, segments);
        EXPECT_EQ(segments, serial.segments);
        for (int r = 0; r < 3; ++r)
        {
          for (std::size_t l = 0; l < pieces[r].owned; ++l)
          {
            const std::int64_t v = pieces[r].ids[l];
            const auto key = std::lower_bound(keys.begin(), keys.end(), parts[r].keyOf[l]) - keys.begin();
            ASSERT_NEAR(parts[r].variation[l], serial.variation[v], 1e-12 * std::abs(serial.variation[v]) + 1e-300)
              << "vertex " << v;
            ASSERT_NEAR(parts[r].density[l], serial.density[v], 1e-12 * std::abs(serial.density[v]) + 1e-300)
              << "vertex " << v;
            ASSERT_EQ(final[key], serial.vertexLabel[v]) << "vertex " << v;
          }
        }
      }
    }
  }
}

} // namespace
} // namespace lps
